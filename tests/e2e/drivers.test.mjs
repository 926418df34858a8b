// The Drivers tab and the driver picker in real headless Chromium: Compare drivers draws one
// run per driver and a metrics table whose numbers are handsim compare's; picking a law in the
// form shows its own parameters, and a speed plan runs as the CLI runs it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pageSuite, openPage, waitStatus, b64url, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');
const env = pageSuite();
const PRESET = 'fs-table-5-1-45kmh-4dof';

function csvRows(text) {
  // handsim compare's CSV; the scenario name is the only quoted field and is not compared
  const lines = text.trim().split('\n');
  const head = lines[0].split(',');
  return lines.slice(1).map((l) => {
    const cells = l.replace(/"[^"]*"/g, 'NAME').split(',');
    return Object.fromEntries(head.map((h, i) => [h, cells[i]]));
  });
}

test('Compare drivers draws 4 runs and a metrics table equal to handsim compare (1e-9)', async () => {
  const scenario = JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/scenarios', PRESET + '.json'), 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  const drawn0 = await page.evaluate(() => window.handsimStats.runsDrawn);
  await page.click('[data-testid=tab-drivers]');
  await page.click('[data-testid=compare-run]');
  await waitStatus(page, 'done');
  const kinds = ['fuzzy_pilot', 'pure_pursuit', 'stanley', 'preview'];
  const state = await page.evaluate(() => ({
    runs: window.handsim.app.runs.map((r) => ({ kind: r.kind, label: r.label, color: r.color })),
    drawn: window.handsimStats.runsDrawn,
    legend: [...document.querySelectorAll('#legend li')].map((li) => li.textContent),
  }));
  assert.deepEqual(state.runs.map((r) => r.kind), kinds);
  assert.equal(new Set(state.runs.map((r) => r.color)).size, 4, 'one colour per driver');
  assert.equal(state.drawn - drawn0, 4);
  assert.ok(state.legend.some((t) => /Stanley/.test(t)), state.legend.join(' | '));
  const cli = csvRows(execFileSync(BIN, ['compare', path.join(ROOT, 'presets/scenarios', PRESET + '.json'), '--drivers', kinds.join(',')], { encoding: 'utf8' }));
  const table = await page.evaluate(() => {
    const heads = [...document.querySelectorAll('[data-testid=compare-table] th[data-kind]')].map((th) => th.dataset.kind);
    return heads.map((kind) => ({
      kind,
      cells: Object.fromEntries([...document.querySelectorAll(`[data-testid=compare-table] td[data-kind="${kind}"][data-key]`)].map((td) => [td.dataset.key, td.dataset.value])),
    }));
  });
  assert.deepEqual(table.map((r) => r.kind), kinds);
  let compared = 0;
  table.forEach((row, i) => {
    assert.equal(cli[i].driver, row.kind);
    for (const [k, v] of Object.entries(row.cells)) {
      const want = Number(cli[i][k]);
      assert.ok(Math.abs(Number(v) - want) <= 1e-9 * Math.max(1, Math.abs(want)), `${row.kind} ${k}: page ${v}, CLI ${cli[i][k]}`);
      compared++;
    }
  });
  assert.ok(compared >= 4 * 6, `${compared} numbers compared`);
  await shot(page, 'drivers-compare.png');
  assert.deepEqual(errors, []);
});

test('picking Stanley in the form shows its parameters; a speed plan runs as handsim run does', async () => {
  const scenario = JSON.parse(fs.readFileSync(path.join(ROOT, 'presets/scenarios/fs-table-5-1-30kmh-2dof.json'), 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  assert.ok(await page.$('#p-driver-fis'), 'the Fuzzy Pilot has a fuzzy system');
  await page.selectOption('#p-driver-kind', 'stanley');
  await page.waitForSelector('#p-driver-cross_track_gain_per_s');
  assert.equal(await page.$('#p-driver-fis'), null, 'no fuzzy system for Stanley');
  await waitStatus(page, 'done');
  await page.check('#p-driver-speed_plan');
  await page.waitForSelector('#p-driver-speed_plan-max_kmh');
  assert.equal(await page.inputValue('#p-driver-speed_plan-max_kmh'), '60');
  await page.waitForFunction(() => window.handsim.app.runs.at(-1)?.names.includes('speed_plan_kmh'), null, { timeout: 20000 });
  await waitStatus(page, 'done');
  const s = await page.evaluate(() => window.handsim.app.runs.at(-1).summary);
  const want = JSON.parse(
    execFileSync(BIN, ['run', path.join(ROOT, 'presets/scenarios/fs-table-5-1-30kmh-2dof.json'), '--set', 'driver.kind=stanley', '--set', 'driver.speed_plan={"max_kmh":60}', '--summary'], { encoding: 'utf8' }),
  );
  for (const k of ['time_s', 'distance_m', 'cross_track_rms_m', 'steer_rate_rms_degps']) {
    assert.ok(Math.abs(s[k] - want[k]) <= 1e-9 * Math.max(1, Math.abs(want[k])), `${k}: page ${s[k]}, CLI ${want[k]}`);
  }
  assert.deepEqual(s.miss_m, want.miss_m);
  // the speed plot shows the planned speed beside the run's
  const series = await page.evaluate(() => window.handsim.plots.plotData('speed_kmh').series.map((x) => x.label));
  assert.ok(series.some((l) => /^planned/.test(l)), series.join(' | '));
  assert.deepEqual(errors, []);
});
