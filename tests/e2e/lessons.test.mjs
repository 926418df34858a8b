// Every lesson step: press "Set this up", wait for its run (and sweep), and check the step's
// "What you should see" claim against the run's numbers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pageSuite, openPage, waitStatus, shot } from './harness.mjs';

const env = pageSuite();

const summaryOf = async (page) => JSON.parse(await page.getAttribute('[data-testid=summary]', 'data-summary'));

/** Opens lesson `n` (its option in the picker), then runs step `k`'s set-up; returns the new
 * run's summary (and waits for the step's sweep, if it has one). */
async function step(page, n, k) {
  await page.evaluate(() => {
    window.handsim.lastSweep = null;
    window.handsim.lastTests = null;
    document.querySelector('[data-testid=summary]').dataset.summary = '';
  });
  if (k === 1) await page.selectOption('[data-testid=lessons]', { index: n });
  else await page.click(`[data-testid=lesson-setup-${k}]`);
  const setup = await page.evaluate(([n, k]) => window.handsim.LESSONS[n - 1].steps[k - 1].setup, [n, k]);
  // a new summary, and the step done (its sweep or test too)
  await page.waitForFunction(
    ([sweep, test]) => {
      const s = document.querySelector('[data-testid=summary]').dataset.summary;
      const done = document.querySelector('[data-testid=status]').textContent === 'done' && window.handsim.app.stepDone;
      return s && done && (!sweep || window.handsim.lastSweep) && (!test || window.handsim.lastTests);
    },
    [!!setup.sweep, !!setup.test],
    { timeout: 120000 },
  );
  return summaryOf(page);
}

test('lesson 1: understeer, the yaw-gain peak at the characteristic speed, oversteer', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const s1 = await step(page, 1, 1);
  assert.equal(s1.steer_characteristic, 'understeer');
  assert.ok(s1.characteristic_speed_kmh > 0);
  await step(page, 1, 2);
  const sweep = await page.evaluate(() => window.handsim.lastSweep);
  const gains = sweep.rows.map((r) => [r.value, r.summary.yaw_gain_ss_per_s]);
  const [vPeak] = gains.reduce((a, b) => (b[1] > a[1] ? b : a));
  assert.ok(Math.abs(vPeak - s1.characteristic_speed_kmh) <= 0.05 * s1.characteristic_speed_kmh, `peak at ${vPeak} km/h, characteristic ${s1.characteristic_speed_kmh}`);
  assert.ok(sweep.rows.at(-1).value >= 1.4 * s1.characteristic_speed_kmh, 'the sweep goes past the peak');
  await shot(page, 'lesson-1-sweep.png');
  const s3 = await step(page, 1, 3);
  assert.equal(s3.steer_characteristic, 'oversteer');
  assert.ok(s3.critical_speed_kmh > 0 && s3.characteristic_speed_kmh === undefined);
  assert.deepEqual(errors, []);
});

test('lesson 2: every target at 30 km/h; misses at 55; the 4DOF car misses first; a sharp corner skips targets', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const s1 = await step(page, 2, 1);
  assert.equal(s1.targets_reached, 7);
  assert.ok(Math.max(...s1.miss_m) <= 1);
  const s2 = await step(page, 2, 2);
  assert.ok(s2.targets_total - s2.targets_reached >= 1, JSON.stringify(s2.miss_m));
  assert.ok(Math.max(...s2.miss_m) > 1, JSON.stringify(s2.miss_m));
  assert.ok(s2.distance_m > s1.distance_m);
  const s3 = await step(page, 2, 3);
  assert.equal(s3.model, '4dof');
  assert.ok(s3.targets_reached < 7, `4DOF hits ${s3.targets_reached}`);
  // the 2DOF car at the same speed hits them all
  const two = await page.evaluate(async () => {
    const { bridge, app } = window.handsim;
    const sc = structuredClone(app.scenario);
    sc.model = '2dof';
    delete sc.driver;
    return (await bridge.run(sc)).summary;
  });
  assert.equal(two.targets_reached, 7);
  const s4 = await step(page, 2, 4);
  assert.equal(s4.targets_skipped, 0, JSON.stringify(s4));
  assert.ok(s4.miss_m[3] > 3 && s4.miss_m[3] < 10 && s4.miss_m[4] > 1 && s4.miss_m[5] <= 1 && s4.miss_m[6] <= 1, JSON.stringify(s4.miss_m));
  const s5 = await step(page, 2, 5);
  assert.ok(s5.targets_skipped >= 1, JSON.stringify(s5));
  assert.ok(s5.time_s < 0.6 * s4.time_s, `${s5.time_s} s against ${s4.time_s} s`);
  assert.match(await page.textContent('[data-testid=summary]'), /skipped/);
  assert.doesNotMatch(await page.textContent('[data-testid=summary]'), /\(completed\)/);
  assert.deepEqual(errors, []);
});

test('lesson 3: yaw control brakes single wheels at a fraction of the maximum; the path hardly changes', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const s1 = await step(page, 3, 1);
  assert.equal(s1.targets_reached, s1.targets_total);
  assert.ok(s1.max_brake_pressure_mpa < 0.1, `${s1.max_brake_pressure_mpa}`);
  const s2 = await step(page, 3, 2);
  assert.ok(s2.max_brake_pressure_mpa > 1 && s2.max_brake_pressure_mpa < 13 / 4, `${s2.max_brake_pressure_mpa}`);
  assert.ok(Math.abs(s2.distance_m - s1.distance_m) < 0.01 * s1.distance_m);
  // the yaw-rate plot carries the reference; the brake plots span up to the 13 MPa maximum
  const shown = await page.evaluate(() => {
    const p = window.handsim.plots;
    const k = p.choices.indexOf('yaw_rate_degps');
    const b = p.choices.indexOf('brake_fl_mpa');
    return { yaw: p.plots[k].series.map((s) => s.label), brakeTop: p.plots[b].scales.y.max };
  });
  assert.ok(shown.yaw.some((l) => /^reference/.test(l)), shown.yaw.join(' | '));
  assert.ok(shown.brakeTop >= 13, `brake plot up to ${shown.brakeTop}`);
  assert.deepEqual(errors, []);
});

test('lesson 4: the Fuzzy Pilot steers hard; the other laws hit all targets with less effort at 45, all drivers miss at 55; Stanley with a speed plan beats 45 km/h', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const s1 = await step(page, 4, 1);
  assert.equal(s1.targets_reached, 7);
  assert.ok(s1.steer_rate_rms_degps > 300, `${s1.steer_rate_rms_degps}`);
  const rows = async () => page.evaluate(() => window.handsim.app.compareRows.map((r) => ({ kind: r.kind, s: r.summary })));
  await step(page, 4, 2);
  const at45 = await rows();
  assert.deepEqual(at45.map((r) => r.kind), ['fuzzy_pilot', 'pure_pursuit', 'stanley', 'preview']);
  const fp = at45[0].s;
  for (const { kind, s } of at45.slice(1)) {
    assert.equal(s.targets_reached, 7, kind);
    assert.ok(s.time_s < fp.time_s && s.distance_m < fp.distance_m, `${kind}: ${s.time_s} s, ${s.distance_m} m`);
    assert.ok(s.steer_rate_rms_degps < 0.2 * fp.steer_rate_rms_degps, `${kind}: ${s.steer_rate_rms_degps} deg/s`);
  }
  await shot(page, 'lesson-4-compare.png');
  await step(page, 4, 3);
  for (const { kind, s } of await rows()) assert.ok(s.targets_reached < s.targets_total, `${kind} at 55 km/h: ${s.miss_m}`);
  const s4 = await step(page, 4, 4);
  assert.equal(s4.targets_reached, 7, JSON.stringify(s4.miss_m));
  assert.ok(s4.time_s < 22.66 && s4.time_s < fp.time_s, `${s4.time_s}`);
  const plan = await page.evaluate(() => Array.from(window.handsim.app.runs.at(-1).col('speed_plan_kmh')));
  assert.ok(Math.min(...plan) < 45 && Math.max(...plan) > 55, `planned ${Math.min(...plan)}-${Math.max(...plan)} km/h`);
  assert.deepEqual(errors, []);
});

test('lesson 5: understeer about 1 deg/g, step response a quarter second with 10 % overshoot, 50 deg lag at 1 Hz, weaker rear tyres turn more', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const metrics = () => page.evaluate(() => window.handsim.lastTests.results[0].outcome.metrics);
  await step(page, 5, 1);
  const m1 = await metrics();
  assert.ok(m1.understeer_gradient_deg_per_g > 0.8 && m1.understeer_gradient_deg_per_g < 1.25, `${m1.understeer_gradient_deg_per_g}`);
  assert.ok(Math.abs(m1.characteristic_speed_kmh - 140) < 10 && Math.abs(m1.max_lat_acc_mps2 - 6.7) < 0.3, JSON.stringify(m1).slice(0, 200));
  await step(page, 5, 2);
  const m2 = await metrics();
  assert.ok(m2.yaw_rate_response_time_s > 0.2 && m2.yaw_rate_response_time_s < 0.32, `${m2.yaw_rate_response_time_s}`);
  assert.ok(m2.yaw_rate_overshoot_pct > 7 && m2.yaw_rate_overshoot_pct < 13, `${m2.yaw_rate_overshoot_pct}`);
  const ratio = m2.lat_acc_response_time_s / m2.yaw_rate_response_time_s;
  assert.ok(ratio > 1.6 && ratio < 2.4, `${ratio}`);
  await step(page, 5, 3);
  const m3 = await metrics();
  const b = m3.bode;
  const g = (hz) => b.find((p) => p.hz === hz).yaw_rate_gain_per_s;
  assert.ok(g(0.3) / g(0.1) > 0.97 && Math.abs(g(1.0) / g(0.1) - 0.75) < 0.05, `${g(0.3) / g(0.1)} ${g(1.0) / g(0.1)}`);
  assert.ok(Math.abs(m3.yaw_rate_phase_1hz_deg + 50) < 5, `${m3.yaw_rate_phase_1hz_deg}`);
  await shot(page, 'lesson-5-bode.png');
  await step(page, 5, 4);
  const m4 = await metrics();
  const rise = m4.yaw_rate_gain_ss_per_s / m2.yaw_rate_gain_ss_per_s;
  assert.ok(rise > 1.3 && rise < 1.5, `${rise}`);
  const slower = m4.yaw_rate_response_time_s / m2.yaw_rate_response_time_s;
  assert.ok(slower > 1.7 && slower < 2.3, `${slower}`);
  assert.deepEqual(errors, []);
});

test('with a lesson open at 1366x768 the summary can be scrolled into view', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url, { width: 1366, height: 768 });
  await waitStatus(page, 'ready');
  await step(page, 2, 1);
  await page.locator('[data-testid=summary]').scrollIntoViewIfNeeded();
  const box = await page.locator('[data-testid=summary] table').boundingBox();
  const { height } = page.viewportSize();
  assert.ok(box && box.y >= 0 && box.y + Math.min(box.height, 100) <= height, JSON.stringify(box));
  await shot(page, 'lesson-open-1366x768.png');
  assert.deepEqual(errors, []);
});

test('lesson 6: D1 misses at 55 km/h; tuning there lowers the cost and hits every target, faster; at 60 km/h the committed tuned system hits every target where D1 loses control', async () => {
  const { page, errors } = await openPage(env.browser, env.srv.url);
  await waitStatus(page, 'ready');
  const s1 = await step(page, 6, 1);
  assert.equal(s1.targets_reached, 6, JSON.stringify(s1.miss_m));
  assert.ok(s1.miss_m[2] > 2 && s1.miss_m[2] < 3.5, JSON.stringify(s1.miss_m));
  assert.equal(await page.evaluate(() => window.handsim.fuzzy.desc.rules.length), 105);
  await step(page, 6, 2);
  const r = await page.evaluate(() => window.handsim.fuzzy.tune.result);
  assert.equal(r.evaluations, 200);
  assert.ok(Math.abs(r.cost_start - 187) < 5, `start ${r.cost_start}`);
  assert.ok(r.best_cost < 20 && r.best_cost > 19, `best ${r.best_cost}`);
  assert.ok(await page.evaluate(() => window.handsim.app.tunedBest?.targets_reached === 7));
  await step(page, 6, 3);
  const [d1, tuned] = await page.evaluate(() => window.handsim.app.runs.map((x) => x.summary));
  assert.equal(tuned.targets_reached, 7);
  assert.ok(tuned.miss_m.every((m) => m <= 1), JSON.stringify(tuned.miss_m));
  assert.ok(tuned.time_s < d1.time_s && d1.time_s > 19.5, `${tuned.time_s} against ${d1.time_s}`);
  assert.ok(await page.evaluate(() => window.handsim.fuzzy.before !== null));
  await shot(page, 'lesson-6-tuned.png');
  await step(page, 6, 4);
  const [a, b] = await page.evaluate(() => window.handsim.app.runs.map((x) => x.summary));
  assert.equal(b.targets_reached, 7);
  assert.ok(b.completed && b.miss_m.every((m) => m <= 1), JSON.stringify(b.miss_m));
  assert.ok(a.lost_control && a.targets_reached < 7, JSON.stringify(a.miss_m));
  assert.deepEqual(errors, []);
});
