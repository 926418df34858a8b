// The Tests tab in real headless Chromium: the step steer and the sine with dwell (ESC on) run
// in the worker, and the scorecard's numbers equal `handsim test` (1e-9); the whole scorecard
// of a car runs with one click.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pageSuite, openPage, waitStatus, b64url, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');
const env = pageSuite();
const PRESET = path.join(ROOT, 'presets/scenarios/fs-table-5-1-45kmh-4dof.json');

async function runTest(page, name, esc) {
  await page.selectOption('[data-testid=test-name]', name);
  if (esc) await page.check('[data-testid=test-esc]');
  else await page.uncheck('[data-testid=test-esc]');
  await page.click('[data-testid=test-run]');
  await page.waitForFunction((n) => window.handsim.lastTests?.results?.[0]?.name === n && document.querySelector('[data-testid=status]').textContent === 'done', name, { timeout: 60000 });
  return page.evaluate(() => [...document.querySelectorAll('[data-testid=scorecard] td[data-key]')].map((td) => [td.dataset.key, td.dataset.value]));
}

function cliTest(name, params) {
  const args = ['test', name, PRESET, ...params.flatMap((p) => ['--param', p])];
  return JSON.parse(execFileSync(BIN, args, { encoding: 'utf8' }));
}

test('the Tests tab runs the step steer and the sine with dwell as handsim test does (1e-9)', async () => {
  const scenario = JSON.parse(fs.readFileSync(PRESET, 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  await page.click('[data-testid=tab-tests]');
  for (const [name, esc, params] of [['iso7401-step', false, []], ['sine-with-dwell', true, ['esc=1']]]) {
    const shown = await runTest(page, name, esc);
    const want = cliTest(name, params);
    assert.ok(shown.length >= 3, `${name}: ${shown.length} values shown`);
    for (const [k, v] of shown) {
      const w = want.metrics[k];
      if (w === null) assert.equal(v, 'null', `${name} ${k}`);
      else assert.ok(Math.abs(Number(v) - w) <= 1e-9 * Math.max(1, Math.abs(w)), `${name} ${k}: page ${v}, CLI ${w}`);
    }
    const pass = await page.evaluate(() => window.handsim.lastTests.results[0].outcome.pass);
    assert.equal(pass, want.pass, `${name} verdict`);
    await shot(page, `tests-${name}.png`);
  }
  assert.deepEqual(errors, []);
});

test("the lane change's speed search on the page's workers finds handsim test's highest passing speed", async () => {
  const scenario = JSON.parse(fs.readFileSync(PRESET, 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  await page.click('[data-testid=tab-tests]');
  await page.check('[data-testid=test-search]');
  await page.selectOption('[data-testid=test-name]', 'iso3888-1');
  await page.click('[data-testid=test-run]');
  await page.waitForFunction(() => window.handsim.lastTests?.results?.[0]?.name === 'iso3888-1' && document.querySelector('[data-testid=status]').textContent === 'done', null, { timeout: 60000 });
  const got = await page.evaluate(() => window.handsim.lastTests.results[0].outcome.metrics.max_passing_speed_kmh);
  const want = cliTest('iso3888-1', ['search_to_kmh=150']).metrics.max_passing_speed_kmh;
  assert.equal(got, want);
  assert.ok(got > 45, `${got}`);
  assert.deepEqual(errors, []);
});

test('Run all gives the scorecard of every test, the sine with dwell with the ESC off and on', async () => {
  const scenario = JSON.parse(fs.readFileSync(PRESET, 'utf8'));
  const { page, errors } = await openPage(env.browser, `${env.srv.url}#s=${b64url(scenario)}`);
  await waitStatus(page, 'done');
  await page.click('[data-testid=tab-tests]');
  await page.click('[data-testid=test-run-all]');
  await page.waitForFunction(() => (window.handsim.lastTests?.results?.length ?? 0) === 7 && document.querySelector('[data-testid=status]').textContent === 'done', null, { timeout: 120000 });
  const r = await page.evaluate(() => window.handsim.lastTests);
  assert.deepEqual(r.results.map((x) => `${x.name}${x.name === 'sine-with-dwell' ? (x.esc ? '+esc' : '-esc') : ''}`), ['iso4138-constant-radius', 'iso7401-step', 'iso7401-frequency', 'iso3888-1', 'iso3888-2', 'sine-with-dwell-esc', 'sine-with-dwell+esc']);
  console.log(`# the whole scorecard of the Formula Student car in the page: ${(r.ms / 1000).toFixed(2)} s`);
  await shot(page, 'tests-scorecard.png');
  assert.deepEqual(errors, []);
});
