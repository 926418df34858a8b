// End-to-end tests of the page in real headless Chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import zlib from 'node:zlib';
import path from 'node:path';
import os from 'node:os';
import { pageSuite, openPage, waitStatus, b64url, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');
const env = pageSuite();

function native(scenario) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-'));
  const sp = path.join(dir, 's.json');
  const cp = path.join(dir, 'r.csv');
  fs.writeFileSync(sp, JSON.stringify(scenario));
  const summary = JSON.parse(execFileSync(BIN, ['run', sp, '--summary', '--out', cp], { encoding: 'utf8' }));
  const lines = fs.readFileSync(cp, 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  const cols = names.map(() => []);
  for (const l of lines.slice(1)) l.split(',').forEach((v, i) => cols[i].push(Number(v)));
  return { summary, names, cols };
}

function compareSummaries(a, b, tol) {
  for (const [k, v] of Object.entries(b)) {
    if (k === 'solver') continue; // run time differs
    if (typeof v === 'number') assert.ok(Math.abs(a[k] - v) <= tol * Math.max(1, Math.abs(v)), `summary.${k}: page ${a[k]} vs native ${v}`);
    else assert.deepEqual(a[k], v, `summary.${k}`);
  }
}

test('page loads, the worker reports ready, a run is drawn, no console errors', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  assert.equal(s.targets_total, 7);
  // one run kept (its pixels on the track: page-checks.test.mjs)
  const drawn = await page.evaluate(() => window.handsim.app.runs.length);
  assert.equal(drawn, 1);
  const plots = await page.locator('.plot-cell canvas').count();
  assert.ok(plots >= 4, `${plots} plot canvases`);
  // the X-Y plot follows the playback: a dot per run on its overlay, which moves with the time
  const dots = async () => page.evaluate(() => {
    const cv = document.querySelector('[data-testid=xy-dots]');
    const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data;
    let n = 0;
    let sx = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) { n++; sx += ((i - 3) / 4) % cv.width; }
    return { n, cx: n ? sx / n : -1 };
  });
  await page.locator('#scrub').fill('3');
  const a = await dots();
  await page.locator('#scrub').fill('15');
  const b = await dots();
  assert.ok(a.n > 20 && b.n > 20, `dot pixels ${a.n}, ${b.n}`);
  assert.ok(Math.abs(a.cx - b.cx) > 2, `the dot moved with the time: x ${a.cx} -> ${b.cx}`);
  await shot(page, 'main-1366x768.png');
  assert.deepEqual(errors, []);
});

test('wasm in the worker gives the same numbers as the native CLI (<= 1e-12 relative)', async () => {
  const scen = JSON.parse(fs.readFileSync(path.join(ROOT, '../shared/contract/constant_steer.json'), 'utf8'));
  const preset = (name) => JSON.parse(fs.readFileSync(path.join(ROOT, `presets/scenarios/${name}.json`), 'utf8'));
  for (const sc of [scen, preset('fs-table-5-1-45kmh-4dof'), preset('brake-in-turn-60kmh-6dof')]) {
    const ref = native(sc);
    const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(sc)}`);
    await waitStatus(page, 'done');
    const got = await page.evaluate(() => {
      const r = window.handsim.app.runs.at(-1);
      return { names: r.names, cols: r.columns.map((c) => Array.from(c)), isF64: r.columns.every((c) => c instanceof Float64Array) };
    });
    assert.ok(got.isF64, 'columns arrive as Float64Array');
    assert.deepEqual(got.names, ref.names);
    let worst = 0;
    ref.cols.forEach((c, i) => c.forEach((v, j) => {
      const w = got.cols[i][j];
      const rel = Math.abs(w - v) / Math.max(1e-300, Math.abs(v), Math.abs(w));
      if (v !== w) worst = Math.max(worst, rel);
    }));
    assert.ok(worst <= 1e-12, `worst relative difference ${worst}`);
    const s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
    compareSummaries(s, ref.summary, 1e-9);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('dragging a target re-runs and overlays a second run', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const pos = await page.evaluate(() => {
    const t = window.handsim.track;
    const [x, y] = t.toScreen(t.points[2]);
    const r = t.canvas.getBoundingClientRect();
    return { x: r.left + x, y: r.top + y };
  });
  await page.mouse.move(pos.x, pos.y);
  await page.mouse.down();
  await page.mouse.move(pos.x + 15, pos.y - 20, { steps: 5 });
  await page.mouse.up();
  await page.waitForFunction(() => window.handsim.app.runs.length === 2, null, { timeout: 10000 });
  await waitStatus(page, 'done');
  const labels = await page.locator('#legend li').allTextContents();
  assert.equal(labels.length, 2);
  assert.match(labels[1], /targets moved/);
  await shot(page, 'drag-overlay.png');
  assert.deepEqual(errors, []);
});

test('a bad link shows an error and the default preset, never a blank page', async () => {
  // a compressed link that is not DEFLATE, and one that unpacks to 8 MB of spaces
  const zbomb = '#z=' + zlib.deflateRawSync(Buffer.alloc(8_000_000, ' ')).toString('base64url');
  for (const bad of ['#s=%%%notbase64', '#s=' + Buffer.from('{ not json').toString('base64url'), '#s=' + 'A'.repeat(300000), '#s=' + b64url({ model: '2dof', speed_kmh: 40 }), '#z=AAAA', zbomb]) {
    const { page } = await openPage(env.browser, env.srv.url + bad);
    await page.waitForFunction(() => {
      const s = document.querySelector('[data-testid=status]').textContent;
      return s !== 'loading' && s !== 'running';
    }, null, { timeout: 20000 });
    const status = await page.textContent('[data-testid=status]');
    const box = await page.textContent('#error-box');
    assert.notEqual(status, 'done', `status for ${bad.slice(0, 30)}`);
    // each message word for word: page-checks.test.mjs
    assert.match(box, /^The link.* The default scenario is shown instead\.$/s, `error shown for ${bad.slice(0, 30)}: ${box}`);
    const name = await page.textContent('#scenario-name');
    assert.ok(name.length > 3);
    const html = await page.evaluate(() => document.body.innerHTML.includes('<script>alert'));
    assert.equal(html, false);
    await page.close();
  }
});

test('every preset runs in the page without console errors', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const res = await page.evaluate(async () => {
    const { bridge, app } = window.handsim;
    const out = [];
    for (const [name, text] of Object.entries(app.presets.scenarios)) {
      try {
        const m = await bridge.run(text);
        out.push({ name, ok: true, rows: m.columns[0].length });
      } catch (e) {
        out.push({ name, ok: false, error: e.message });
      }
    }
    return out;
  });
  const failed = res.filter((r) => !r.ok);
  assert.deepEqual(failed, []);
  assert.ok(res.length >= 40, `${res.length} presets`);
  // and each one's values sit inside the forms' ranges (no field shows an error when it loads)
  const flagged = await page.evaluate(() => {
    const sel = document.getElementById('preset');
    const out = [];
    for (const o of [...sel.options].filter((x) => x.value)) {
      sel.value = o.value;
      sel.dispatchEvent(new Event('change'));
      for (const i of document.querySelectorAll('#params [aria-invalid=true]')) out.push(`${o.value}: ${i.id} = ${i.value}`);
    }
    return out;
  });
  assert.deepEqual(flagged, []);
  assert.deepEqual(errors, []);
});

test('fuzzy panel: load yaw_control.fis, move a slider, a rule row strength changes', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=tab-fuzzy]');
  await page.setInputFiles('[data-testid=fuzzy-file]', path.join(ROOT, '../shared/fis/yaw_control.fis'));
  await page.waitForFunction(() => document.querySelectorAll('[data-testid=fuzzy-rules] tr').length === 127, null, { timeout: 10000 });
  const before = await page.evaluate(() => [...document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]')].map((r) => Number(r.dataset.strength)));
  await page.locator('[data-testid=fuzzy-slider-0]').fill('10');
  await page.waitForFunction((b) => {
    const now = [...document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]')].map((r) => Number(r.dataset.strength));
    return now.some((v, i) => v !== b[i]);
  }, before, { timeout: 5000 });
  await shot(page, 'fuzzy-panel.png');
  // the aggregated sets the worker returns on request (sampled lazily where one consequent
  // fired): each output's value is its set's centroid on the 101-point grid
  const fisText = fs.readFileSync(path.join(ROOT, '../shared/fis/yaw_control.fis'), 'utf8');
  const ranges = [...fisText.split('[Output').slice(1)].map((sec) => /Range=\[([^\]]+)\]/.exec(sec)[1].trim().split(/\s+/).map(Number));
  const r = await page.evaluate(() => window.handsim.bridge.request('fisEval', { handle: 'panel', x: [10, 0, 6, 0, 0, 40], aggregated: true }));
  assert.equal(r.aggregated.length, ranges.length);
  let sets = 0;
  r.aggregated.forEach((mu, j) => {
    const [lo, hi] = ranges[j];
    const xs = Array.from({ length: mu.length }, (_, i) => lo + (i * (hi - lo)) / (mu.length - 1));
    const area = mu.reduce((a, m) => a + m, 0);
    if (area === 0) return;
    sets += 1;
    const c = xs.reduce((a, x, i) => a + x * mu[i], 0) / area;
    assert.ok(Math.abs(c - r.y[j]) <= 1e-9 * (hi - lo), `output ${j}: centroid ${c} vs ${r.y[j]}`);
  });
  assert.ok(sets >= 5, `${sets} outputs with a set`);
  // a malformed file shows its problems in the panel
  const bad = path.join(os.tmpdir(), 'bad.fis');
  fs.writeFileSync(bad, fs.readFileSync(path.join(ROOT, '../shared/fis/path_2dof.fis'), 'utf8').replace("'trimf',[-2 0 2]", "'trimf',[2 0 -2]").replace('NumMFs=7', 'NumMFs=6'));
  await page.setInputFiles('[data-testid=fuzzy-file]', bad);
  await page.waitForFunction(() => /problem/.test(document.querySelector('.fz-msg').textContent), null, { timeout: 5000 });
  const msg = await page.textContent('.fz-msg');
  assert.match(msg, /line \d+/);
  assert.deepEqual(errors, []);
});

test('own files: a tyre table and a vehicle through the file pickers run as the CLI runs them; a bad vehicle file says why', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('text=Load your own files');
  // a tyre table: the default Formula Student scenario on the Goodyear table
  const tyreFile = path.join(ROOT, 'presets/tyres/goodyear-fsae.json');
  await page.setInputFiles('#load-tyre', tyreFile);
  await page.waitForFunction(() => window.handsim.app.runs.length === 1 && document.querySelector('[data-testid=status]').textContent === 'done');
  let scenario = await page.evaluate(() => window.handsim.app.scenario);
  assert.equal(scenario.vehicle.tyre.table.name, JSON.parse(fs.readFileSync(tyreFile, 'utf8')).name);
  let s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  compareSummaries(s, native(scenario).summary, 1e-9);
  // a vehicle: the Table 4.6 car
  const n = await page.evaluate(() => window.handsim.app.runCounter);
  await page.setInputFiles('#load-vehicle', path.join(ROOT, 'presets/vehicles/carsimed-1700.json'));
  await page.waitForFunction((k) => window.handsim.app.runCounter > k && document.querySelector('[data-testid=status]').textContent === 'done', n);
  scenario = await page.evaluate(() => window.handsim.app.scenario);
  assert.equal(scenario.vehicle.mass_kg, 1700);
  s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  compareSummaries(s, native(scenario).summary, 1e-9);
  // a vehicle file with a bad value: the page says which key and why, and keeps working
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-'));
  const bad = path.join(dir, 'bad-vehicle.json');
  fs.writeFileSync(bad, JSON.stringify({ ...JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/vehicles/carsimed-1700.json'), 'utf8')), mass_kg: -3 }));
  await page.setInputFiles('#load-vehicle', bad);
  await page.waitForFunction(() => /mass_kg/.test(document.querySelector('[data-testid=status]').textContent));
  const status = await page.textContent('[data-testid=status]');
  assert.match(status, /mass_kg.*-3/);
  // and the field with the bad value says so itself
  assert.equal(await page.getAttribute('#p-vehicle-mass_kg', 'aria-invalid'), 'true');
  assert.deepEqual(errors, []);
});

test('sweep view: speed sweep with progress, and the 1920x1080 layout', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url, { width: 1920, height: 1080 });
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  await shot(page, 'main-1920x1080.png');
  await page.click('[data-testid=tab-sweep]');
  await page.click('[data-testid=sweep-run]');
  await waitStatus(page, 'done', 60000);
  const v = await page.evaluate(() => document.getElementById('sweep-progress').value);
  assert.equal(v, 1);
  // four plots (their numbers against the CLI's: page-checks.test.mjs)
  assert.ok((await page.locator('#sweep-plots canvas').count()) >= 4);
  await shot(page, 'sweep.png');
  // the view's sweep, spread over several workers, gives the rows of one worker, in order
  const same = await page.evaluate(async () => {
    const { bridge, app, sweepOnWorkers } = window.handsim;
    const text = JSON.stringify(app.scenario);
    const values = [20, 25, 30, 35, 40];
    const one = await bridge.request('sweep', { scenario: text, key: 'speed_kmh', values });
    const many = await sweepOnWorkers(text, 'speed_kmh', values);
    const strip = (rows) => rows.map((r) => ({ value: r.value, s: { ...r.summary, solver: undefined } }));
    return { equal: JSON.stringify(strip(one.rows)) === JSON.stringify(strip(many.rows)), order: many.rows.map((r) => r.value) };
  });
  assert.ok(same.equal, 'several workers give the same rows as one');
  assert.deepEqual(same.order, [20, 25, 30, 35, 40]);
  assert.deepEqual(errors, []);
});

test('share button makes a (compressed #z=) link that reproduces the scenario', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.fill('#p-speed_kmh', '33');
  await page.dispatchEvent('#p-speed_kmh', 'change');
  await waitStatus(page, 'done');
  await page.click('[data-testid=share]');
  // the link is compressed asynchronously (CompressionStream): wait until it is there
  await page.waitForFunction(() => document.querySelector('[data-testid=share-link]').value.includes('#'));
  const link = await page.inputValue('[data-testid=share-link]');
  // the page makes the compressed form (#z=), shorter than the contract's #s= of the same scenario
  assert.match(link, /#z=[A-Za-z0-9_-]+$/);
  const scenario = await page.evaluate(() => window.handsim.app.scenario);
  assert.ok(link.split('#z=')[1].length < b64url(scenario).length * 0.75, 'z link shorter than s link');
  const { page: p2 } = await openPage(env.browser, link);
  await waitStatus(p2, 'done');
  const a = await page.getAttribute('[data-testid=summary]', 'data-summary');
  const b = await p2.getAttribute('[data-testid=summary]', 'data-summary');
  const [sa, sb] = [JSON.parse(a), JSON.parse(b)];
  delete sa.solver;
  delete sb.solver;
  assert.deepEqual(sa, sb);
  // an invalid field is not sent: inline error, status says so
  await page.fill('#p-vehicle-mass_kg', '-3');
  await page.dispatchEvent('#p-vehicle-mass_kg', 'change');
  assert.match(await page.textContent('[data-testid=status]'), /Mass/);
  assert.deepEqual(errors, []);
});

test("the page's sweep rows equal handsim sweep's (the time-limit rule lives in the core)", async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const preset = 'fs-table-5-1-45kmh-2dof';
  const cli = execFileSync(BIN, ['sweep', preset, '--vary', 'speed_kmh=10:60:10'], { encoding: 'utf8' }).trim().split('\n');
  const head = cli[0].split(',');
  const rows = await page.evaluate(async (name) => {
    const { bridge, app } = window.handsim;
    const values = [10, 20, 30, 40, 50, 60];
    return (await bridge.request('sweep', { scenario: app.presets.scenarios[name], key: 'speed_kmh', values })).rows;
  }, preset);
  assert.equal(rows.length, cli.length - 1);
  rows.forEach((r, i) => {
    const want = Object.fromEntries(cli[i + 1].split(',').map((v, k) => [head[k], v]));
    assert.equal(r.error, null);
    assert.equal(String(r.summary.completed), want.completed, `${r.value} km/h completed`);
    assert.equal(r.summary.targets_reached, Number(want.targets_reached));
    for (const k of ['time_s', 'distance_m', 'max_lat_acc_mps2', 'max_sideslip_deg']) {
      assert.ok(Math.abs(r.summary[k] - Number(want[k])) <= 1e-9 * Math.max(1, Math.abs(r.summary[k])), `${r.value} km/h ${k}: page ${r.summary[k]}, CLI ${want[k]}`);
    }
    assert.equal(r.summary.end_reason, want.end_reason);
  });
  // the slowest point got the scaled time limit and finished the path
  assert.equal(rows[0].summary.end_reason, 'path_completed');
  assert.deepEqual(errors, []);
});

test('the forms come from the core schema: labels, units, ranges and a message naming the field', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const schema = JSON.parse(execFileSync(BIN, ['schema'], { encoding: 'utf8' }));
  const shown = await page.evaluate(() =>
    [...document.querySelectorAll('#params [data-key]')].map((el) => ({ key: el.dataset.key, label: document.querySelector(`label[for="${el.id}"]`).textContent, unit: el.nextElementSibling.textContent })),
  );
  assert.ok(shown.length > 15, `${shown.length} fields`);
  for (const f of shown) {
    assert.ok(schema[f.key], `${f.key} is a schema key`);
    assert.equal(f.label, schema[f.key].label, f.key);
    assert.equal(f.unit, schema[f.key].unit === '-' ? '' : schema[f.key].unit, f.key);
  }
  // the mass has no upper bound in the core, so none in the page
  await page.fill('#p-vehicle-mass_kg', '250000');
  await page.dispatchEvent('#p-vehicle-mass_kg', 'change');
  assert.equal(await page.getAttribute('#p-vehicle-mass_kg', 'aria-invalid'), 'false');
  // a comma decimal is refused with a message, not read as another number
  await page.fill('#p-speed_kmh', '0,9');
  await page.dispatchEvent('#p-speed_kmh', 'change');
  assert.equal(await page.getAttribute('#p-speed_kmh', 'aria-invalid'), 'true');
  assert.match(await page.textContent('#p-speed_kmh ~ .field-error'), /^Speed uses a comma: write 0\.9$/);
  assert.deepEqual(errors, []);
});

test('the service worker caches every module of the page', () => {
  const sw = fs.readFileSync(path.join(ROOT, 'www/sw.js'), 'utf8');
  for (const f of fs.readdirSync(path.join(ROOT, 'www'))) {
    if (f === 'sw.js' || !/\.(js|css|svg)$/.test(f)) continue;
    assert.ok(sw.includes(`'www/${f}'`), `www/sw.js does not cache www/${f}`);
  }
});

test('after one visit the page works offline: reload without a network, and a run still works', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(env.srv.url);
  await waitStatus(page, 'ready');
  // the service worker is installed (its files cached) and controls the page
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
  });
  await context.setOffline(true);
  await page.reload();
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  assert.equal(s.targets_total, 7);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the embed view runs a #s= link and shows its summary; Share offers the iframe', async () => {
  const sc = JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/scenarios/fs-table-5-1-30kmh-2dof.json'), 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}?embed=1#s=${b64url(sc)}`, { width: 900, height: 560 });
  await waitStatus(page, 'done');
  const s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  assert.equal(s.name, sc.name);
  assert.equal(s.targets_reached, 7);
  assert.ok(await page.isVisible('[data-testid=summary] table'));
  assert.ok(await page.isVisible('[data-testid=track]'));
  assert.equal(await page.isVisible('#side'), false);
  assert.equal(await page.locator('.plot-cell:visible').count(), 1);
  await shot(page, 'embed-900x560.png');
  const full = await openPage(env.browser, env.srv.url);
  await waitStatus(full.page, 'ready');
  await full.page.click('[data-testid=share]');
  // the link is made asynchronously (compressed)
  await full.page.waitForFunction(() => document.querySelector('[data-testid=share-embed]').value !== '');
  const frame = await full.page.inputValue('[data-testid=share-embed]');
  assert.match(frame, /^<iframe src="[^"]*\?embed=1#[sz]=/);
  assert.deepEqual(errors, []);
});

test('the Fuzzy tab is readable: each plot over where its terms are, with names, units and MATLAB-verbose rules', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=tab-fuzzy]');
  await page.waitForFunction(() => document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]').length === 105, null, { timeout: 10000 });
  // D1's Error1 runs over ±360 deg, its terms within about ±18: the plot and slider span the terms
  const s = await page.evaluate(() => {
    const sl = document.querySelector('[data-testid=fuzzy-slider-0]');
    return { min: Number(sl.min), max: Number(sl.max), name: document.querySelector('.fz-name').textContent, title: document.querySelector('.fz-var canvas').title };
  });
  assert.ok(s.min > -60 && s.min < -10 && s.max < 60 && s.max > 10, JSON.stringify(s));
  assert.equal(s.name, 'Error1 (deg)');
  assert.match(s.title, /terms .*zero/);
  const rule = await page.textContent('[data-testid=fuzzy-rules] tr[data-rule="0"] .fz-rule');
  assert.match(rule, /^1\. If \(Error1 is [^)]+\) and \(Error2 is [^)]+\) and \(Distance is [^)]+\) then \(SteerAngle is [^)]+\) \(1\)$/);
  // strengths print rounded (no 1e-15 noise)
  const nums = await page.evaluate(() => [...document.querySelectorAll('.fz-strength span')].map((e) => e.textContent).filter(Boolean));
  assert.ok(nums.every((t) => !/e-/.test(t)), nums.join(' '));
  await shot(page, 'fuzzy-tab.png');
  assert.deepEqual(errors, []);
});

test('dragging a target re-drives the car live: paths drawn during the drag, the last one the final position, the drop equals handsim run', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const start = await page.evaluate(() => window.handsimStats.runsDrawn);
  const [x, y] = await page.evaluate(() => window.handsim.app.scenario.manoeuvre.points_m[3]);
  const a = await page.evaluate(([x, y]) => window.handsimTrack.toScreen(x, y), [x, y]);
  const b = await page.evaluate(([x, y]) => window.handsimTrack.toScreen(x, y - 10), [x, y]);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) {
    await page.mouse.move(a.x + ((b.x - a.x) * i) / 20, a.y + ((b.y - a.y) * i) / 20);
    await page.waitForTimeout(16);
  }
  // the pointer rests: the runs catch up, and the last path drawn is the final position's
  await page.waitForFunction(() => window.handsim.track.runs.at(-1)?.label === 'live' && JSON.stringify(window.handsim.track.runs.at(-1).scenario.manoeuvre.points_m) === JSON.stringify(window.handsim.track.points));
  const during = await page.evaluate(() => window.handsimStats.runsDrawn);
  assert.ok(during - start >= 3, `${during - start} paths drawn during the drag`);
  await page.mouse.up();
  await page.waitForFunction(() => window.handsim.app.runs.length === 2);
  await waitStatus(page, 'done');
  const { scenario, summary } = await page.evaluate(() => {
    const r = window.handsim.app.runs.at(-1);
    return { scenario: r.scenario, summary: r.summary };
  });
  compareSummaries(summary, native(scenario).summary, 1e-9);
  assert.deepEqual(errors, []);
});

test('plots against distance travelled: runs at two speeds on one distance axis, each at its own distance', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  await page.fill('#p-speed_kmh', '55');
  await page.click('[data-testid=run]');
  await page.waitForFunction(() => window.handsim.app.runs.length === 2 && document.querySelector('[data-testid=status]').textContent === 'done');
  await page.selectOption('[data-testid=plot-x]', 'distance_travelled_m');
  const got = await page.evaluate(() => {
    const { app, plots } = window.handsim;
    const u = plots.plots[0];
    const ch = plots.choices[0];
    const cols = app.runs.map((r) => ({ d: [...r.col('distance_travelled_m')], t: [...r.col('t_s')], y: [...r.col(ch)] }));
    return { x: [...u.data[0]], ys: u.data.slice(1, 3).map((c) => [...c]), cols, label: u.axes[0].label };
  });
  assert.equal(got.label, 'distance travelled (m)');
  // the x axis is the distances of the run that drives furthest; each run's values are its own
  // at that distance (linear interpolation between its samples, written here again)
  const far = got.cols[0].d.at(-1) > got.cols[1].d.at(-1) ? 0 : 1;
  assert.deepEqual(got.x, got.cols[far].d);
  const at = (xs, ys, x) => {
    const j = xs.findIndex((v) => v >= x);
    if (j <= 0) return ys[Math.max(j, 0)];
    return ys[j - 1] + ((ys[j] - ys[j - 1]) * (x - xs[j - 1])) / (xs[j] - xs[j - 1]);
  };
  for (const k of [0, 1]) {
    const { d, y } = got.cols[k];
    let checked = 0;
    got.x.forEach((x, i) => {
      if (i % 97 || x > d.at(-1)) return;
      assert.ok(Math.abs(got.ys[k][i] - at(d, y, x)) <= 1e-9 * Math.max(1, Math.abs(y[0])), `run ${k + 1} at ${x} m`);
      checked++;
    });
    assert.ok(checked > 5, `run ${k + 1}: ${checked} points checked`);
    // beyond its own last distance a run draws nothing
    got.x.forEach((x, i) => x > d.at(-1) && assert.equal(got.ys[k][i], null));
  }
  // the playback cursor stands at the distance the furthest run had reached at that time
  const cur = await page.evaluate(() => {
    const { plots, app } = window.handsim;
    plots.setTime(5);
    const u = plots.plots[0];
    return { x: u.posToVal(u.cursor.left, 'x') };
  });
  const { d, t } = got.cols[far];
  assert.ok(Math.abs(cur.x - at(t, d, 5)) < 0.02 * at(t, d, 5), `cursor at ${cur.x} m against ${at(t, d, 5)} m`);
  await shot(page, 'plots-distance.png');
  assert.deepEqual(errors, []);
});

test('the model picker offers the 6DOF model from the core, and a 6DOF run has pitch, heave and slip-ratio channels', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const options = await page.$$eval('#p-model option', (os) => os.map((o) => o.value));
  assert.deepEqual(options.filter((o) => o.endsWith('dof')), ['2dof', '4dof', '6dof']);
  await page.selectOption('#p-model', '6dof');
  await page.click('[data-testid=run]');
  await page.waitForFunction(() => window.handsim.app.runs.at(-1)?.names.includes('pitch_deg'));
  await waitStatus(page, 'done');
  const got = await page.evaluate(() => {
    const r = window.handsim.app.runs.at(-1);
    const col = (n) => Array.from(r.columns[r.names.indexOf(n)]);
    return { names: r.names, pitch: col('pitch_deg') };
  });
  for (const n of ['pitch_deg', 'pitch_rate_degps', 'heave_m', 'fx_fl_n', 'slip_ratio_rr']) assert.ok(got.names.includes(n), n);
  assert.ok(got.pitch.some((v) => v !== 0), 'the body pitches');
  await shot(page, 'model-6dof.png');
  assert.deepEqual(errors, []);
  await page.close();
});
