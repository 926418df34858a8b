// Browser benchmark (prints figures, asserts nothing): the same runs in the worker (wasm) as
// examples/bench_runs.rs natively, and the latency from a dropped target to the new run drawn.
//   node tests/e2e/bench.mjs        (after scripts/build-web)
import fs from 'node:fs';
import path from 'node:path';
import { serve, launch, openPage, waitStatus, b64url, ROOT } from './harness.mjs';

const srv = await serve();
const browser = await launch();
try {
  const { page } = await openPage(browser, srv.url);
  await waitStatus(page, 'ready');
  const res = await page.evaluate(async () => {
    const { bridge, app } = window.handsim;
    // request to reply, and the medians of the worker's share and of the run itself (the
    // core's own clock, summary.solver.run_time_ms: the figure to hold against native)
    const time = async (name, reps, sets = {}) => {
      const s = JSON.parse(app.presets.scenarios[name]);
      Object.assign(s, sets);
      const text = JSON.stringify(s);
      await bridge.run(text);
      const worker = [];
      const core = [];
      const t0 = performance.now();
      for (let i = 0; i < reps; i++) {
        const m = await bridge.run(text);
        worker.push(m.worker_ms);
        core.push(m.summary.solver.run_time_ms);
      }
      const med = (v) => v.sort((a, b) => a - b)[Math.floor(v.length / 2)];
      return `${((performance.now() - t0) / reps).toFixed(2)} ms request to reply, ${med(worker).toFixed(2)} ms in the worker, run itself ${med(core).toFixed(2)} ms`;
    };
    const out = {};
    out['10 s 4DOF open loop (Dunlop)'] = await time('carsimed-constant-steer-40kmh', 20, { duration_s: 10 });
    out['FS path 45 km/h 2DOF'] = await time('fs-table-5-1-45kmh-2dof', 10);
    out['FS path 45 km/h 4DOF'] = await time('fs-table-5-1-45kmh-4dof', 10);
    const base = JSON.parse(app.presets.scenarios['fs-table-5-1-45kmh-2dof']);
    const values = [];
    for (let v = 10; v <= 60; v += 5) values.push(v);
    const t0 = performance.now();
    await bridge.request('sweep', { scenario: JSON.stringify({ ...base, duration_s: 150 }), key: 'speed_kmh', values });
    out['11-speed sweep 2DOF in the worker'] = `${(performance.now() - t0).toFixed(2)} ms`;
    return out;
  });
  for (const [k, v] of Object.entries(res)) console.log(`wasm (Chromium worker): ${k}: ${v}`);
  // fuzzy engine alone in wasm: the golden inputs of D1 and D2 in one batch per message,
  // timed inside the worker (median of 7 messages of 10 batches), as examples/bench_fuzzy.rs
  for (const name of ['path_2dof', 'yaw_control']) {
    const dir = path.join(ROOT, 'tests/golden/fis');
    const text = fs.readFileSync(path.join(dir, `${name}.fis`), 'utf8');
    const nIn = Number(/NumInputs=(\d+)/.exec(text)[1]);
    const rows = fs.readFileSync(path.join(dir, `${name}.csv`), 'utf8').trim().split('\n').slice(1)
      .map((l) => l.split(',').slice(0, nIn).map(Number));
    const us = await page.evaluate(async ({ text, rows, name }) => {
      const { bridge } = window.handsim;
      await bridge.request('fisLoad', { text, handle: `bench-${name}` });
      const x = rows.flat();
      const per = [];
      for (let k = 0; k < 7; k++) {
        const r = await bridge.request('fisEvalBatch', { handle: `bench-${name}`, x, repeat: 10 });
        per.push((r.ms_per_batch * 1000) / rows.length);
      }
      per.sort((a, b) => a - b);
      return per[3];
    }, { text, rows, name });
    console.log(`wasm (Chromium worker): fuzzy ${name}, ${rows.length} cases: ${us.toFixed(3)} us/eval (median)`);
  }
  // drop latency, Formula Student 4DOF: 3 pages, 4 drags each (a user drags again and again).
  // The first drag on a fresh page comes 1 s after the page has drawn its first run, as a
  // person's would; it still runs some page code for the first time (the plots' update for a
  // second run)
  const sc = JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/scenarios/fs-table-5-1-45kmh-4dof.json'), 'utf8'));
  const first = [];
  const later = [];
  for (let k = 0; k < 3; k++) {
    const { page: p2 } = await openPage(browser, `${srv.url}#s=${b64url(sc)}`);
    await waitStatus(p2, 'done');
    // a person needs about a second to find a target and press the mouse on it
    await p2.waitForTimeout(1000);
    for (let d = 0; d < 4; d++) {
      const pos = await p2.evaluate(() => {
        const t = window.handsim.track;
        const [x, y] = t.toScreen(t.points[3]);
        const r = t.canvas.getBoundingClientRect();
        return { x: r.left + x, y: r.top + y, n: window.handsim.app.runCounter };
      });
      await p2.mouse.move(pos.x, pos.y);
      await p2.mouse.down();
      await p2.mouse.move(pos.x + (d % 2 ? -8 : 8), pos.y + (d % 2 ? -5 : 5), { steps: 3 });
      await p2.mouse.up();
      await p2.waitForFunction((n) => window.handsim.app.runCounter > n && document.querySelector('[data-testid=status]').textContent === 'done', pos.n);
      const r = await p2.evaluate(() => ({ ms: window.handsim.app.lastRunMs, ...window.handsim.app.lastRunBreakdown }));
      (d === 0 ? first : later).push(r);
    }
    await p2.close();
  }
  const med = (rows, k) => {
    const v = rows.map((p) => p[k]).sort((a, b) => a - b);
    return v[Math.floor(v.length / 2)];
  };
  for (const [label, rows] of [['first drag on a fresh page', first], ['later drags', later]]) {
    const ms = rows.map((r) => r.ms).sort((a, b) => a - b);
    console.log(`drop to drawn, FS 4DOF 45 km/h, ${label} (${rows.length}): median ${med(rows, 'ms').toFixed(1)} ms (min ${ms[0].toFixed(1)}, max ${ms[ms.length - 1].toFixed(1)}); in the worker ${med(rows, 'worker_ms').toFixed(1)} ms, request to reply ${med(rows, 'reply_ms').toFixed(1)} ms, drawing ${med(rows, 'draw_ms').toFixed(1)} ms (plots ${med(rows, 'plots_ms').toFixed(1)}, track ${med(rows, 'track_ms').toFixed(1)})`);
  }
} finally {
  await browser.close();
  srv.server.close();
}
