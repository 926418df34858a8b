// Live what-if with the sliders, and a pinned reference, in real headless Chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pageSuite, openPage, waitStatus, b64url, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');
const env = pageSuite();
const PRESET = path.join(ROOT, 'presets/scenarios/fs-table-5-1-45kmh-2dof.json');

test('sliding the speed re-drives the car live; the release is a run equal to handsim run (1e-9)', async () => {
  const scenario = JSON.parse(fs.readFileSync(PRESET, 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  const r = await page.evaluate(async () => {
    const sl = document.querySelector('[data-slider-for=speed_kmh]');
    const before = window.handsimStats.runsDrawn;
    const runs = window.handsim.app.runs.length;
    for (const v of [46, 47, 48, 49, 50]) {
      sl.value = String(v);
      sl.dispatchEvent(new Event('input'));
      await new Promise((res) => setTimeout(res, 40));
    }
    // the paths drawn while sliding are live ones: no run is added until the release
    const during = { drawn: window.handsimStats.runsDrawn - before, runs: window.handsim.app.runs.length - runs };
    sl.dispatchEvent(new Event('change'));
    return { during, box: document.querySelector('#p-speed_kmh').value };
  });
  assert.ok(r.during.drawn >= 2, `${r.during.drawn} live paths drawn`);
  assert.equal(r.during.runs, 0);
  assert.equal(r.box, '50');
  await page.waitForFunction(() => window.handsim.app.runs.length === 2 && document.querySelector('[data-testid=status]').textContent === 'done');
  const s = await page.evaluate(() => window.handsim.app.runs.at(-1).summary);
  const want = JSON.parse(execFileSync(BIN, ['run', PRESET, '--set', 'speed_kmh=50', '--summary'], { encoding: 'utf8' }));
  for (const k of ['time_s', 'distance_m', 'max_lat_acc_mps2', 'max_yaw_rate_degps']) {
    assert.ok(Math.abs(s[k] - want[k]) <= 1e-9 * Math.max(1, Math.abs(want[k])), `${k}: page ${s[k]}, CLI ${want[k]}`);
  }
  assert.deepEqual(s.miss_m, want.miss_m);
  assert.deepEqual(errors, []);
});

test('a pinned run is the reference: the summary shows every later run beside it with the differences', async () => {
  const scenario = JSON.parse(fs.readFileSync(PRESET, 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  await page.click('[data-testid=pin-run-1]');
  await page.fill('#p-vehicle-mass_kg', '360');
  await page.dispatchEvent('#p-vehicle-mass_kg', 'change');
  await page.waitForFunction(() => window.handsim.app.runs.length === 2 && document.querySelector('[data-testid=reference-diff]'));
  const got = await page.evaluate(() => {
    const [a, b] = window.handsim.app.runs.map((r) => r.summary);
    const rows = Object.fromEntries([...document.querySelectorAll('[data-testid=reference-diff] tr[data-key]')].map((tr) => [tr.dataset.key, Number(tr.dataset.diff)]));
    return { rows, want: { Time: b.time_s - a.time_s, 'Distance driven': b.distance_m - a.distance_m, 'Peak yaw rate': b.max_yaw_rate_degps - a.max_yaw_rate_degps, 'Peak lat. acc.': b.max_lat_acc_mps2 - a.max_lat_acc_mps2, 'Worst miss': Math.max(...b.miss_m) - Math.max(...a.miss_m) }, legend: document.querySelector('#legend').textContent };
  });
  for (const [k, v] of Object.entries(got.want)) assert.equal(got.rows[k], v, k);
  assert.ok(got.rows['Distance driven'] !== 0, 'the heavier car drives another path');
  assert.match(got.legend, /reference/);
  await shot(page, 'reference-pinned.png');
  assert.deepEqual(errors, []);
});
