// Browser benchmark (prints figures, asserts nothing): the same runs in the worker (wasm) as
// examples/bench_runs.rs natively, and the latency from a dropped target to the new run drawn.
//   node tests/e2e/bench.mjs        (after scripts/build-web)
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { serve, launch, openPage, waitStatus, b64url, ROOT } from './harness.mjs';

const srv = await serve();
const browser = await launch();
try {
  const { page } = await openPage(browser, srv.url);
  await waitStatus(page, 'ready');
  // The same run in the worker and natively, one right after the other: this VM's speed drifts
  // within minutes, so only interleaved runs give a ratio
  const med = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  // natively: examples/profile_run repeats the run in one process (warm, as the worker's runs
  // are) and prints the median of the run itself
  const prof = path.join(ROOT, 'target/release/examples/profile_run');
  const native = (name, sets, reps) => {
    if (!fs.existsSync(prof)) return null;
    const args = [name, String(reps), ...Object.entries(sets).map(([k, v]) => `${k}=${v}`)];
    const m = /run itself ([0-9.]+) ms/.exec(execFileSync(prof, args, { encoding: 'utf8' }));
    return m ? Number(m[1]) : null;
  };
  {
    const ns = await page.evaluate(async () => {
      const { bridge } = window.handsim;
      await bridge.request('benchRhs', { n: 200000 }); // warm-up (V8 tiers the wasm up)
      const v = [];
      for (let i = 0; i < 5; i++) v.push((await bridge.request('benchRhs', { n: 500000 })).ns);
      return v.sort((a, b) => a - b)[2];
    });
    console.log(`wasm (Chromium worker): 4DOF RHS (table tyres): ${ns.toFixed(1)} ns per evaluation (median of 5 batches)`);
  }
  for (const [label, name, reps, sets] of [
    ['10 s 4DOF open loop (Dunlop)', 'carsimed-constant-steer-40kmh', 20, { duration_s: 10 }],
    ['FS path 45 km/h 2DOF', 'fs-table-5-1-45kmh-2dof', 10, {}],
    ['FS path 45 km/h 4DOF', 'fs-table-5-1-45kmh-4dof', 10, {}],
  ]) {
    // request to reply, and the medians of the worker's share and of the run itself (the core's
    // own clock: the figure to hold against native)
    const w = await page.evaluate(async ({ name, reps, sets }) => {
      const { bridge, app } = window.handsim;
      const s = { ...JSON.parse(app.presets.scenarios[name]), ...sets };
      const text = JSON.stringify(s);
      // warm-up: V8 first runs wasm from its baseline compiler and tiers hot functions up
      for (let i = 0; i < 5; i++) await bridge.run(text);
      const worker = [];
      const core = [];
      const t0 = performance.now();
      for (let i = 0; i < reps; i++) {
        const m = await bridge.run(text);
        worker.push(m.worker_ms);
        core.push(m.summary.solver.run_time_ms);
      }
      return { reply: (performance.now() - t0) / reps, worker, core };
    }, { name, reps, sets });
    const n = native(name, sets, reps);
    const core = med(w.core);
    const vs = n === null ? ' (no target/release/examples/profile_run: cargo build --release --examples)' : `; native ${n.toFixed(2)} ms, wasm/native ${(core / n).toFixed(2)}`;
    console.log(`wasm (Chromium worker): ${label}: ${w.reply.toFixed(2)} ms request to reply, ${med(w.worker).toFixed(2)} ms in the worker, run itself ${core.toFixed(2)} ms${vs}`);
  }
  // the 11-speed sweep in the page's worker, then as the sweep view runs it (on one worker
  // per core, up to 4; the extra workers made before the timing)
  const sweep = await page.evaluate(async () => {
    const { bridge, app, sweepOnWorkers } = window.handsim;
    const base = JSON.parse(app.presets.scenarios['fs-table-5-1-45kmh-2dof']);
    const text = JSON.stringify({ ...base, duration_s: 150 });
    const values = [];
    for (let v = 10; v <= 60; v += 5) values.push(v);
    // one warm-up of each (the extra workers start and compile their wasm), then 3 of each
    await sweepOnWorkers(text, 'speed_kmh', values);
    const one = [];
    const pool = [];
    let workers = 1;
    for (let k = 0; k < 3; k++) {
      let t0 = performance.now();
      await bridge.request('sweep', { scenario: text, key: 'speed_kmh', values });
      one.push(performance.now() - t0);
      t0 = performance.now();
      workers = (await sweepOnWorkers(text, 'speed_kmh', values)).workers;
      pool.push(performance.now() - t0);
    }
    // the same one-worker sweep between two timings of a fixed workload in the same worker (a
    // batch of 4DOF right-hand sides), as examples/speed_targets brackets the native runs: a
    // sweep counts as uncontended when both timings lie within 10 % of the workload's fastest
    // (this VM's cores are shared: the selection is made on the workload, not on the sweep)
    const work = async () => (await bridge.request('benchRhs', { n: 100000 })).ns;
    const bracketed = [];
    let before = await work();
    for (let k = 0; k < 15; k++) {
      const t0 = performance.now();
      await bridge.request('sweep', { scenario: text, key: 'speed_kmh', values });
      const ms = performance.now() - t0;
      const after = await work();
      bracketed.push({ ms, before, after });
      before = after;
    }
    return { one, pool, workers, bracketed };
  });
  console.log(`wasm (Chromium worker): 11-speed sweep 2DOF in the worker: median ${med(sweep.one).toFixed(2)} ms; on ${sweep.workers} workers (the sweep view): median ${med(sweep.pool).toFixed(2)} ms`);
  {
    const { bracketed } = sweep;
    const fastest = Math.min(...bracketed.flatMap((r) => [r.before, r.after]));
    const calm = bracketed.filter((r) => r.before <= 1.1 * fastest && r.after <= 1.1 * fastest).map((r) => r.ms);
    const all = bracketed.map((r) => r.ms);
    const calmText = calm.length ? `median ${med(calm).toFixed(2)} ms over ${calm.length} uncontended` : 'none uncontended';
    console.log(`wasm (Chromium worker): 11-speed sweep 2DOF in the worker, between timings of a fixed workload: ${calmText} of ${all.length} (all: median ${med(all).toFixed(2)} ms, fastest ${Math.min(...all).toFixed(2)} ms; workload fastest ${fastest.toFixed(1)} ns per RHS)`);
  }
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
  const memory = [];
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
    if (k === 0) {
      // memory after a page has shown a run and four drags (five runs overlaid)
      const mem = await p2.evaluate(async () => ({
        runs: window.handsim.app.runs.length,
        js: performance.memory?.usedJSHeapSize,
        wasm: (await window.handsim.bridge.request('memory', {})).wasm_bytes,
      }));
      memory.push(`page with ${mem.runs} runs overlaid: JS heap ${(mem.js / 2 ** 20).toFixed(1)} MiB, the worker's wasm memory ${(mem.wasm / 2 ** 20).toFixed(1)} MiB`);
    }
    await p2.close();
  }
  const medOf = (rows, k) => med(rows.map((p) => p[k]));
  for (const [label, rows] of [['first drag on a fresh page', first], ['later drags', later]]) {
    const ms = rows.map((r) => r.ms).sort((a, b) => a - b);
    console.log(`drop to drawn, FS 4DOF 45 km/h, ${label} (${rows.length}): median ${medOf(rows, 'ms').toFixed(1)} ms (min ${ms[0].toFixed(1)}, max ${ms[ms.length - 1].toFixed(1)}); in the worker ${medOf(rows, 'worker_ms').toFixed(1)} ms, request to reply ${medOf(rows, 'reply_ms').toFixed(1)} ms, drawing ${medOf(rows, 'draw_ms').toFixed(1)} ms (plots ${medOf(rows, 'plots_ms').toFixed(1)}, track ${medOf(rows, 'track_ms').toFixed(1)})`);
  }
  for (const m of memory) console.log(`memory, ${m}`);

  // live what-if: a 2 s drag of target 2 with the pointer moving at 60 events per second, and
  // the speed slider slid at 60 events per second; 3 drags per model, medians over the drags
  const pct = (v, q) => [...v].sort((a, b) => a - b)[Math.min(v.length - 1, Math.floor(q * v.length))];
  for (const model of ['2dof', '4dof']) {
    const s2 = { ...JSON.parse(fs.readFileSync(path.join(ROOT, `presets/scenarios/fs-table-5-1-45kmh-${model}.json`), 'utf8')) };
    const { page: p3 } = await openPage(browser, `${srv.url}#s=${b64url(s2)}`);
    await waitStatus(p3, 'done');
    const rates = [];
    const lat = [];
    for (let d = 0; d < 3; d++) {
      const pos = await p3.evaluate(() => {
        const t = window.handsim.track;
        const [x, y] = t.toScreen(t.points[2]);
        const r = t.canvas.getBoundingClientRect();
        window.handsim.app.liveLatencies = [];
        return { x: r.left + x, y: r.top + y, drawn: window.handsimStats.runsDrawn };
      });
      await p3.mouse.move(pos.x, pos.y);
      await p3.mouse.down();
      // the moves are paced inside the page (a round trip to the browser per move takes longer
      // than a sixtieth of a second); the press and the release are real
      const during = await p3.evaluate(async ({ x, y }) => {
        const cv = window.handsim.track.canvas;
        const t0 = performance.now();
        let latest = null;
        for (let i = 1; i <= 120; i++) {
          latest = { clientX: x + 30 * Math.sin(i / 19), clientY: y + 20 * Math.sin(i / 13) };
          cv.dispatchEvent(new PointerEvent('pointermove', { ...latest, bubbles: true, pointerId: 1, buttons: 1, pointerType: 'mouse' }));
          const wait = t0 + i * (1000 / 60) - performance.now();
          if (wait > 0) await new Promise((res) => setTimeout(res, wait));
        }
        return { secs: (performance.now() - t0) / 1000, drawn: window.handsimStats.runsDrawn, lat: window.handsim.app.liveLatencies, latest };
      }, pos);
      const secs = during.secs;
      await p3.mouse.move(during.latest.clientX, during.latest.clientY);
      await p3.mouse.up();
      await waitStatus(p3, 'done');
      rates.push((during.drawn - pos.drawn) / secs);
      lat.push(...during.lat);
    }
    console.log(`live drag, FS ${model.toUpperCase()} 45 km/h, 2 s at 60 moves/s: median ${med(rates).toFixed(1)} path redraws per second (of ${rates.map((r) => r.toFixed(1)).join(', ')}); move to path drawn median ${med(lat).toFixed(1)} ms, p95 ${pct(lat, 0.95).toFixed(1)} ms (${lat.length} paths)`);
    // the speed slider, 40 to 50 km/h and back, 2 s at 60 events per second
    const slide = [];
    const slat = [];
    for (let d = 0; d < 3; d++) {
      const r = await p3.evaluate(async () => {
        const sl = document.querySelector('[data-slider-for=speed_kmh]');
        window.handsim.app.liveLatencies = [];
        const before = window.handsimStats.runsDrawn;
        const t0 = performance.now();
        for (let i = 1; i <= 120; i++) {
          sl.value = String(45 + 5 * Math.sin(i / 10));
          sl.dispatchEvent(new Event('input'));
          const wait = t0 + i * (1000 / 60) - performance.now();
          if (wait > 0) await new Promise((res) => setTimeout(res, wait));
        }
        const secs = (performance.now() - t0) / 1000;
        const drawn = window.handsimStats.runsDrawn - before;
        sl.dispatchEvent(new Event('change'));
        return { rate: drawn / secs, lat: window.handsim.app.liveLatencies };
      });
      await waitStatus(p3, 'done');
      slide.push(r.rate);
      slat.push(...r.lat);
    }
    console.log(`live slide of the speed, FS ${model.toUpperCase()} 45 km/h, 2 s at 60 events/s: median ${med(slide).toFixed(1)} path redraws per second; slide to path drawn median ${med(slat).toFixed(1)} ms, p95 ${pct(slat, 0.95).toFixed(1)} ms`);
    await p3.close();
  }
} finally {
  await browser.close();
  srv.server.close();
}
