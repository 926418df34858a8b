// Browser tests that read what the page shows and compare it with a value known beforehand:
// the track's pixels on the path a run drove, the exact words of every bad-link message, the
// numbers inside the sweep plots, the five-run overlay and Clear runs, and the worker's crash
// and restart.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import zlib from 'node:zlib';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pageSuite, openPage, waitStatus, b64url, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');
const env = pageSuite();
const RUN_COLOR = [0x00, 0x72, 0xb2]; // the first run's colour (www/ui.js RUN_COLORS[0])

/** The track canvas's colours near the screen point of a world point: the pixel closest to
 * `rgb` in a 5x5 device-pixel window (lines are antialiased), as [r, g, b, distance]. */
async function trackColourNear(page, xy, rgb) {
  return page.evaluate(({ xy, rgb }) => {
    const t = window.handsim.track;
    const [sx, sy] = t.toScreen(xy);
    const dpr = t.canvas.width / t.canvas.getBoundingClientRect().width;
    const d = t.canvas.getContext('2d').getImageData(Math.round(sx * dpr) - 2, Math.round(sy * dpr) - 2, 5, 5).data;
    let best = [0, 0, 0, Infinity];
    for (let i = 0; i < d.length; i += 4) {
      const dist = Math.hypot(d[i] - rgb[0], d[i + 1] - rgb[1], d[i + 2] - rgb[2]);
      if (d[i + 3] > 0 && dist < best[3]) best = [d[i], d[i + 1], d[i + 2], dist];
    }
    return best;
  }, { xy, rgb });
}

test('the track shows the run in its colour where the car drove, and not where it did not', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const pts = await page.evaluate(() => {
    const r = window.handsim.app.runs[0];
    const x = r.columns[r.index.get('x_m')];
    const y = r.columns[r.index.get('y_m')];
    // three points along the drive, away from the targets' markers
    return [0.3, 0.55, 0.8].map((f) => [x[Math.floor(f * x.length)], y[Math.floor(f * x.length)]]);
  });
  for (const p of pts) {
    const [r, g, b, dist] = await trackColourNear(page, p, RUN_COLOR);
    assert.ok(dist < 40, `at (${p.map((v) => v.toFixed(1))}) the track shows rgb(${r},${g},${b}), not the run's colour`);
  }
  // 8 m to the side of the middle point there is no run
  const [mx, my] = pts[1];
  const side = await trackColourNear(page, [mx, my + 8], RUN_COLOR);
  assert.ok(side[3] > 120, `8 m off the path the track shows rgb(${side.slice(0, 3)}): no run there`);
  assert.deepEqual(errors, []);
});

test('every kind of bad link says exactly what is wrong, and the default scenario is shown', async () => {
  const tail = ' The default scenario is shown instead.';
  // the core's words for a scenario without a vehicle, from the CLI
  let coreWords;
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-')), 'no-vehicle.json');
  fs.writeFileSync(file, JSON.stringify({ model: '2dof', speed_kmh: 40 }));
  try {
    execFileSync(BIN, ['run', file, '--summary'], { stdio: ['pipe', 'pipe', 'pipe'] });
  } catch (e) {
    coreWords = String(e.stderr).replace(/^handsim: /, '').trim();
  }
  assert.ok(coreWords && coreWords.includes('vehicle'), `the CLI refuses the scenario: ${coreWords}`);
  const zbomb = '#z=' + zlib.deflateRawSync(Buffer.alloc(8_000_000, ' ')).toString('base64url');
  const cases = [
    ['#s=%%%notbase64', 'The link is damaged: it contains characters that base64url does not use.'],
    // base64 with its padding: '=' is not base64url's
    ['#s=' + Buffer.from('{"a":1}').toString('base64'), 'The link is damaged: it contains characters that base64url does not use.'],
    ['#s=' + 'A'.repeat(200_001), 'The link is too long (200001 characters; at most 200000).'],
    ['#s=' + b64url([1, 2, 3]), 'The link does not hold a scenario object.'],
    ['#s=' + b64url('a string'), 'The link does not hold a scenario object.'],
    ['#s=' + Buffer.from('null').toString('base64url'), 'The link does not hold a scenario object.'],
    [zbomb, 'The link is damaged and cannot be read (it unpacks to more than 4000000 bytes).'],
    ['#s=' + b64url({ model: '2dof', speed_kmh: 40 }), `The link's scenario cannot be used:\n${coreWords}\n`],
  ];
  // messages that carry the browser's own words: their form, with the browser's part matched
  const patterns = [
    ['#s=' + Buffer.from([0x7b, 0xff, 0xfe, 0x7d]).toString('base64url'), /^The link is damaged and cannot be read \(.*(utf-8|UTF-8|encoded data).*\)\.$/],
    ['#s=' + Buffer.from('{ not json').toString('base64url'), /^The link is damaged and cannot be read \(.*JSON.*\)\.$/],
    ['#z=AAAA', /^The link is damaged and cannot be read \(.+\)\.$/],
  ];
  const open = async (hash) => {
    const { page } = await openPage(env.browser, env.srv.url + hash);
    await page.waitForFunction(() => {
      const s = document.querySelector('[data-testid=status]').textContent;
      return s !== 'loading' && s !== 'running';
    }, null, { timeout: 20000 });
    const box = await page.textContent('#error-box');
    const status = await page.textContent('[data-testid=status]');
    const preset = await page.inputValue('#preset');
    await page.close();
    return { box, status, preset };
  };
  for (const [hash, want] of cases) {
    const got = await open(hash);
    assert.equal(got.box, want + tail, `for ${hash.slice(0, 40)}`);
    assert.equal(got.status, want, `status for ${hash.slice(0, 40)}`);
    assert.equal(got.preset, 'fs-table-5-1-40kmh-2dof');
  }
  for (const [hash, re] of patterns) {
    const got = await open(hash);
    assert.ok(got.box.endsWith(tail), `for ${hash.slice(0, 40)}: ${got.box}`);
    assert.match(got.box.slice(0, -tail.length), re, `for ${hash.slice(0, 40)}`);
  }
});

test("the sweep plots hold each run's summary at each value", async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=tab-sweep]');
  await page.fill('[data-testid=sweep-key]', 'speed_kmh');
  await page.fill('#sweep-start', '30');
  await page.fill('#sweep-stop', '50');
  await page.fill('#sweep-step', '10');
  await page.click('[data-testid=sweep-run]');
  await waitStatus(page, 'done', 60000);
  const plotted = await page.evaluate(() => window.handsim.sweepPlots.map((u) => ({ label: u.series[1].label, x: Array.from(u.data[0]), y: Array.from(u.data[1]) })));
  const csv = execFileSync(BIN, ['sweep', 'fs-table-5-1-40kmh-2dof', '--vary', 'speed_kmh=30:50:10', '--jobs', '1'], { encoding: 'utf8' }).trim().split('\n');
  const head = csv[0].split(',');
  const rows = csv.slice(1).map((l) => Object.fromEntries(l.split(',').map((v, i) => [head[i], v])));
  const want = {
    'Time to complete (s)': rows.map((r) => Number(r.time_s)),
    'Distance driven (m)': rows.map((r) => Number(r.distance_m)),
    'Largest miss (m)': rows.map((r) => Number(r.miss_max_m)),
    'Targets hit': rows.map((r) => Number(r.targets_reached)),
  };
  assert.deepEqual(plotted.map((p) => p.label), Object.keys(want));
  for (const p of plotted) {
    assert.deepEqual(p.x, [30, 40, 50]);
    // the CLI prints shortest round-trip decimals: the same doubles
    assert.deepEqual(p.y, want[p.label], p.label);
  }
  assert.deepEqual(errors, []);
});

test('at most five runs are overlaid, the oldest dropped first, and Clear runs empties the track', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  for (let i = 0; i < 6; i++) {
    await page.click('[data-testid=run]');
    await page.waitForFunction((n) => window.handsim.app.runCounter === n, i + 1, { timeout: 20000 });
    await waitStatus(page, 'done');
  }
  const shown = await page.evaluate(() => ({ n: window.handsim.app.runs.map((r) => r.n), legend: document.querySelectorAll('#legend li').length, count: document.getElementById('run-count').textContent }));
  assert.deepEqual(shown.n, [2, 3, 4, 5, 6], 'the first run was dropped');
  assert.equal(shown.legend, 5);
  assert.equal(shown.count, '5 of 5 runs shown');
  const mid = await page.evaluate(() => {
    const r = window.handsim.app.runs[0];
    const x = r.columns[r.index.get('x_m')];
    const y = r.columns[r.index.get('y_m')];
    return [x[Math.floor(0.55 * x.length)], y[Math.floor(0.55 * x.length)]];
  });
  await shot(page, 'five-runs.png');
  await page.click('#clear-runs');
  const cleared = await page.evaluate(() => ({ runs: window.handsim.app.runs.length, legend: document.querySelectorAll('#legend li').length, count: document.getElementById('run-count').textContent, summary: document.querySelector('[data-testid=summary]').getAttribute('data-summary') }));
  assert.deepEqual(cleared, { runs: 0, legend: 0, count: '0 of 5 runs shown', summary: cleared.summary });
  assert.ok(!cleared.summary, `no summary after Clear runs: ${cleared.summary}`);
  // none of the five colours is left where the runs were drawn
  for (const rgb of [[0x00, 0x72, 0xb2], [0xd5, 0x5e, 0x00], [0x00, 0x9e, 0x73], [0xcc, 0x79, 0xa7], [0xe6, 0x9f, 0x00]]) {
    const c = await trackColourNear(page, mid, rgb);
    assert.ok(c[3] > 60, `rgb(${rgb}) is gone after Clear runs: rgb(${c.slice(0, 3)})`);
  }
  assert.deepEqual(errors, []);
});

test('a crashed worker is reported, restarted, and the next run works', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  await page.evaluate(() => (window.crashedWorker = window.handsim.bridge.worker));
  // the error event a worker's uncaught exception fires
  await page.evaluate(() => window.handsim.bridge.worker.dispatchEvent(new ErrorEvent('error', { message: 'Uncaught RangeError: test' })));
  assert.equal(await page.textContent('#error-box'), 'simulation worker crashed: Uncaught RangeError: test — restarting it.');
  await waitStatus(page, 'ready');
  const state = await page.evaluate(() => ({ crashes: window.handsim.bridge.crashes, fresh: window.crashedWorker !== window.handsim.bridge.worker }));
  assert.deepEqual(state, { crashes: 1, fresh: true });
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  const s = JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));
  assert.equal(s.targets_total, 7);
  // the page error the crash printed is the only one
  assert.ok(errors.every((e) => /crashed|RangeError/.test(e)), errors.join('\n'));
});
