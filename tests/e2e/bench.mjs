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
    const time = async (name, reps, sets = {}) => {
      const s = JSON.parse(app.presets.scenarios[name]);
      Object.assign(s, sets);
      const text = JSON.stringify(s);
      await bridge.run(text);
      const t0 = performance.now();
      for (let i = 0; i < reps; i++) await bridge.run(text);
      return (performance.now() - t0) / reps;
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
    out['11-speed sweep 2DOF in the worker'] = performance.now() - t0;
    return out;
  });
  for (const [k, v] of Object.entries(res)) console.log(`wasm (Chromium worker): ${k}: ${v.toFixed(2)} ms`);
  // drop latency, Formula Student 4DOF
  const sc = JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/scenarios/fs-table-5-1-45kmh-4dof.json'), 'utf8'));
  const lat = [];
  for (let k = 0; k < 5; k++) {
    const { page: p2 } = await openPage(browser, `${srv.url}#s=${b64url(sc)}`);
    await waitStatus(p2, 'done');
    const pos = await p2.evaluate(() => {
      const t = window.handsim.track;
      const [x, y] = t.toScreen(t.points[3]);
      const r = t.canvas.getBoundingClientRect();
      return { x: r.left + x, y: r.top + y, n: window.handsim.app.runCounter };
    });
    await p2.mouse.move(pos.x, pos.y);
    await p2.mouse.down();
    await p2.mouse.move(pos.x + 8, pos.y + 5, { steps: 3 });
    await p2.mouse.up();
    await p2.waitForFunction((n) => window.handsim.app.runCounter > n && document.querySelector('[data-testid=status]').textContent === 'done', pos.n);
    lat.push(await p2.evaluate(() => window.handsim.app.lastRunMs));
    await p2.close();
  }
  lat.sort((a, b) => a - b);
  console.log(`drop to drawn, FS 4DOF 45 km/h: median ${lat[2].toFixed(1)} ms (min ${lat[0].toFixed(1)}, max ${lat[4].toFixed(1)})`);
} finally {
  await browser.close();
  srv.server.close();
}
