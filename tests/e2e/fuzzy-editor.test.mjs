// The Fuzzy panel's editor and tuner in real headless Chromium: drag, type, undo, rules, drive,
// download, share, and tune (against handsim tune with the same seed and budget).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { pageSuite, openPage, waitStatus, shot, ROOT } from './harness.mjs';

const BIN = path.join(ROOT, 'target/release/handsim');

/** Waits until the panel's last check is done. */
const settled = (page) => page.waitForFunction(() => !window.handsim.fuzzy.checking && !window.handsim.fuzzy.waiting);
const env = pageSuite();

async function openFuzzy(url = env.srv.url) {
  const { page, errors } = await openPage(env.browser, url);
  await waitStatus(page, ['ready', 'done']);
  await page.click('[data-testid=tab-fuzzy]');
  await page.waitForFunction(() => document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]').length > 0 && window.handsim.fuzzy.valid, null, { timeout: 15000 });
  await settled(page);
  return { page, errors };
}


const surface = (page) => page.evaluate(() => Array.from(window.handsim.fuzzy.surface ?? []));

test('editor: a typed bad parameter lists its problem with its place, undo clears it, a dragged break point changes the surface', async () => {
  const { page, errors } = await openFuzzy();
  const before = await surface(page);
  // Error1's second term is D1's "zero", trimf [-2 0 2]: typed out of order
  await page.click('[data-testid=fuzzy-edit-inputs-0]');
  const field = '[data-testid=fuzzy-params-inputs-0-1]';
  assert.equal(await page.inputValue(field), '-2 0 2');
  await page.fill(field, '2 0 -2');
  await page.press(field, 'Tab');
  await page.waitForFunction(() => !document.querySelector('[data-testid=fuzzy-problems]').hidden);
  const problems = await page.textContent('[data-testid=fuzzy-problems]');
  assert.match(problems, /input 1 Error1, term 2 zero: .*trimf needs a <= b <= c/);
  assert.equal(await page.isDisabled('[data-testid=fuzzy-drive]'), true, 'an invalid system cannot be driven');
  // Ctrl+Z outside a field being typed in: back to D1, no problems
  await page.click('[data-testid=fuzzy-state]');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => document.querySelector('[data-testid=fuzzy-problems]').hidden);
  await settled(page);
  assert.equal(await page.inputValue(field), '-2 0 2');
  assert.deepEqual(await surface(page), before);
  // drag Low+'s peak (trimf [0 2 14], b = 2) 4 deg to the left: a trimf keeps a <= b <= c, so it
  // stops at a = 0
  const low = '[data-testid=fuzzy-params-inputs-0-4]';
  assert.equal(await page.inputValue(low), '0 2 14');
  const h = await page.evaluate(() => {
    const cv = document.querySelectorAll('.fz-var canvas')[0];
    const p = cv._plot;
    const hd = p.handles.find((x) => x.term === 4 && x.param === 1);
    const r = cv.getBoundingClientRect();
    const s = r.width / cv.width;
    return { x: r.left + hd.x * s, y: r.top + hd.y * s, perDeg: (p.W / (p.hi - p.lo)) * s };
  });
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await page.mouse.move(h.x - 1 * h.perDeg, h.y, { steps: 4 });
  await page.mouse.move(h.x - 4 * h.perDeg, h.y, { steps: 4 });
  await page.mouse.up();
  await settled(page);
  assert.equal(await page.inputValue(low), '0 0 14', 'the peak is held at a');
  const after = await surface(page);
  assert.notDeepEqual(after, before, 'the surface follows the drag');
  assert.equal(await page.isHidden('[data-testid=fuzzy-problems]'), true);
  // and Ctrl+Y redoes nothing after a new edit (the drag cleared the redo list)
  assert.equal(await page.isDisabled('[data-testid=fuzzy-redo]'), true);
  await shot(page, 'fuzzy-editor.png');
  assert.deepEqual(errors, []);
});

test('editor: a rule changed and driven changes the run, the run before stays beside it; the download is the edited system and reads back identical', async () => {
  const { page, errors } = await openFuzzy();
  // a run, and the rule that fires most 5 s into it (the panel follows the playback) now steers
  // hard left
  await page.click('[data-testid=run]');
  await waitStatus(page, 'done');
  await page.locator('#scrub').fill('5');
  await page.waitForFunction(() => [...document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]')].some((r) => Number(r.dataset.strength) > 0));
  const k = await page.evaluate(() => {
    const rows = [...document.querySelectorAll('[data-testid=fuzzy-rules] tr[data-rule]')];
    return rows.reduce((a, r) => (Number(r.dataset.strength) > Number(a.dataset.strength) ? r : a)).dataset.rule;
  });
  const sel = `[data-testid=fuzzy-rule-${k}-consequent-0]`;
  const opts = await page.evaluate((s) => [...document.querySelector(s).options].map((o) => [o.value, o.textContent]), sel);
  await page.selectOption(sel, opts.find((o) => o[1] === 'Left/fast')[0]);
  await settled(page);
  assert.match(await page.textContent(`[data-testid=fuzzy-rules] tr[data-rule="${k}"] .fz-rule`), /then \(SteerAngle is Left\/fast\) \(1\)$/);
  await page.click('[data-testid=fuzzy-drive]');
  await page.waitForFunction(() => window.handsim.app.runs.length === 2 && document.querySelector('[data-testid=status]').textContent === 'done', null, { timeout: 20000 });
  const [a, b] = await page.evaluate(() => window.handsim.app.runs.map((r) => r.summary));
  assert.notEqual(a.distance_m, b.distance_m, 'the edited rule drives differently');
  const legend = await page.locator('#legend li').allTextContents();
  assert.match(legend[1], /Fuzzy system .*→ 2DOFModel \(edited\)/);
  // the run with the edited system is what the CLI gives with the same file
  const text = await page.evaluate(() => window.handsim.fuzzy.text);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-fz-'));
  const sp = path.join(dir, 's.json');
  fs.writeFileSync(sp, JSON.stringify(await page.evaluate(() => window.handsim.app.runs[1].scenario)));
  const cli = JSON.parse(execFileSync(BIN, ['run', sp, '--summary'], { encoding: 'utf8' }));
  assert.ok(Math.abs(cli.distance_m - b.distance_m) <= 1e-12 * cli.distance_m, `${cli.distance_m} against ${b.distance_m}`);
  // download: the file is the edited system, passes handsim fis check, and reads back the same
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=fuzzy-download]')]);
  const file = path.join(dir, dl.suggestedFilename());
  await dl.saveAs(file);
  assert.equal(fs.readFileSync(file, 'utf8'), text);
  assert.match(execFileSync(BIN, ['fis', 'check', file], { encoding: 'utf8' }), /ok \(Mamdani, 3 inputs, 1 outputs, 105 rules\)/);
  const edited = await page.evaluate(() => window.handsim.fuzzy.desc);
  await page.setInputFiles('[data-testid=fuzzy-file]', file);
  await page.waitForFunction((n) => window.handsim.fuzzy.name === n && window.handsim.fuzzy.valid, path.basename(file));
  assert.deepEqual(await page.evaluate(() => window.handsim.fuzzy.desc), edited);
  assert.deepEqual(errors, []);
});

test('editor: terms and rules added, renamed, retyped and removed; the methods; a share link reopens the edited system with the same run', async () => {
  const { page, errors } = await openFuzzy();
  const d1 = await page.evaluate(() => window.handsim.fuzzy.desc);
  await page.click('[data-testid=fuzzy-edit-inputs-2]');
  const nTerms = () => page.evaluate(() => window.handsim.fuzzy.desc.inputs[2].terms.length);
  assert.equal(await nTerms(), 3);
  await page.click('[data-testid=fuzzy-add-term-inputs-2]');
  await settled(page);
  assert.equal(await nTerms(), 4);
  // rename and retype the new term
  const name = '[data-key="inputs-2-term-3-name"]';
  await page.fill(name, 'near');
  await page.press(name, 'Enter');
  await settled(page);
  await page.selectOption('[data-key="inputs-2-term-3-type"]', 'gaussmf');
  await settled(page);
  const t = await page.evaluate(() => window.handsim.fuzzy.desc.inputs[2].terms[3]);
  assert.equal(t.name, 'near');
  assert.equal(t.type, 'gaussmf');
  assert.ok(t.params[0] > 0 && t.params[1] > 0 && t.params[1] < 12, JSON.stringify(t));
  // a rule that uses it, duplicated, then the term removed: its rules use "any" there
  const rules = () => page.evaluate(() => window.handsim.fuzzy.desc.rules.length);
  const n0 = await rules();
  await page.click('[data-testid=fuzzy-add-rule]');
  await settled(page);
  assert.equal(await rules(), n0 + 1);
  await page.selectOption(`[data-testid=fuzzy-rule-${n0}-antecedent-2]`, '4');
  await settled(page);
  assert.match(await page.textContent(`[data-testid=fuzzy-rules] tr[data-rule="${n0}"] .fz-rule`), /If \(Distance is near\) then \(SteerAngle is Right\/fast\)/);
  await page.click(`[data-testid=fuzzy-rules] tr[data-rule="${n0}"] button[title^=Duplicate]`);
  await settled(page);
  assert.equal(await rules(), n0 + 2);
  await page.click('[aria-label="Remove term near of Distance"]');
  await settled(page);
  assert.equal(await nTerms(), 3);
  const last = await page.evaluate(() => window.handsim.fuzzy.desc.rules.slice(-2).map((r) => r.antecedent));
  assert.deepEqual(last, [[0, 0, 0], [0, 0, 0]]);
  // a rule deleted, the OR of a rule, a method
  await page.click(`[data-testid=fuzzy-rule-delete-${n0 + 1}]`);
  await settled(page);
  assert.equal(await rules(), n0 + 1);
  await page.selectOption('[data-key="rule-0-join"]', 'or');
  await page.selectOption('[data-testid=fuzzy-method-defuzz]', 'bisector');
  await settled(page);
  const d = await page.evaluate(() => window.handsim.fuzzy.desc);
  assert.equal(d.rules[0].or, true);
  assert.equal(d.methods.defuzz, 'bisector');
  assert.match(await page.textContent('[data-testid=fuzzy-rules] tr[data-rule="0"] .fz-rule'), /\) or \(/);
  // every edit undone: D1 as loaded; every edit redone: the edited system
  const clickWhile = async (id) => {
    let n = 0;
    while (!(await page.isDisabled(`[data-testid=${id}]`))) {
      await page.click(`[data-testid=${id}]`);
      await settled(page);
      n++;
    }
    return n;
  };
  assert.equal(await clickWhile('fuzzy-undo'), 10);
  assert.deepEqual(await page.evaluate(() => window.handsim.fuzzy.desc), d1);
  assert.equal(await clickWhile('fuzzy-redo'), 10);
  assert.deepEqual(await page.evaluate(() => window.handsim.fuzzy.desc), d);
  await page.click('[data-testid=fuzzy-drive]');
  await page.waitForFunction(() => window.handsim.app.runs.length === 2 && document.querySelector('[data-testid=status]').textContent === 'done', null, { timeout: 20000 });
  await page.click('[data-testid=share]');
  await page.waitForFunction(() => document.querySelector('[data-testid=share-link]').value.includes('#z='));
  const link = await page.inputValue('[data-testid=share-link]');
  const { page: p2, errors: e2 } = await openFuzzy(link);
  await waitStatus(p2, 'done');
  assert.deepEqual(await p2.evaluate(() => window.handsim.fuzzy.desc), d);
  const s1 = JSON.parse(await page.evaluate(() => JSON.stringify(window.handsim.app.runs[1].summary)));
  const s2 = JSON.parse(await p2.getAttribute('[data-testid=summary]', 'data-summary'));
  delete s1.solver;
  delete s2.solver;
  assert.deepEqual(s2, s1);
  assert.deepEqual(errors, []);
  assert.deepEqual(e2, []);
});

test('tuner: Tune with a small budget on the workers reports a best cost at most the start, the same as handsim tune with that seed; the result opens in the editor with the MFs before drawn', async () => {
  const { page, errors } = await openFuzzy();
  await page.click('[data-testid=fuzzy-tune-box] summary');
  await page.fill('[data-testid=fuzzy-tune-speeds]', '45');
  await page.fill('[data-testid=fuzzy-tune-budget]', '60');
  await page.fill('[data-testid=fuzzy-tune-seed]', '3');
  await page.click('[data-testid=fuzzy-tune]');
  await page.waitForFunction(() => window.handsim.fuzzy.tune.result, null, { timeout: 120000 });
  const r = await page.evaluate(() => window.handsim.fuzzy.tune.result);
  assert.equal(r.evaluations, 60);
  assert.ok(r.best_cost <= r.cost_start, `${r.best_cost} against ${r.cost_start}`);
  assert.match(await page.textContent('[data-testid=fuzzy-tune-status]'), /done: 60 evaluations, best cost/);
  // the CLI with the same scenario, speed, budget and seed finds the same
  const cli = await cliTune(page, 45, ['--budget', '60', '--seed', '3']);
  assert.equal(cli.method, 'de');
  assert.equal(r.cost_start, cli.cost_start);
  assert.equal(r.best_cost, cli.cost_best);
  // the best run was drawn while it improved; open the result: an undoable edit, MFs before dashed
  assert.ok(await page.evaluate(() => window.handsim.app.tunedBest?.targets_total > 0));
  await page.click('[data-testid=fuzzy-tune-open]');
  // opening reads the result in the worker before the edit's check starts: wait for the edit
  await page.waitForFunction(() => window.handsim.fuzzy.undo.length > 0 && window.handsim.fuzzy.before !== null);
  await settled(page);
  const [a, b] = await page.evaluate(() => [window.handsim.fuzzy.text, window.handsim.fuzzy.tune.result.best]);
  assert.equal(a, b);
  assert.ok(await page.evaluate(() => window.handsim.fuzzy.before !== null));
  assert.equal(await page.isDisabled('[data-testid=fuzzy-undo]'), false);
  await shot(page, 'fuzzy-tuned.png');
  assert.deepEqual(errors, []);
});

test('formats: an FLL and an FCL file load in the Fuzzy panel; the .fll download is what handsim fis convert writes', async () => {
  const { page, errors } = await openFuzzy();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-fll-'));
  const fll = path.join(dir, 'd1.fll');
  execFileSync(BIN, ['fis', 'convert', 'path-2dof', '--to', 'fll', '--out', fll]);
  await page.setInputFiles('[data-testid=fuzzy-file]', fll);
  await page.waitForFunction(() => window.handsim.fuzzy.name === 'd1.fll' && window.handsim.fuzzy.valid);
  assert.equal(await page.evaluate(() => window.handsim.fuzzy.desc.rules.length), 105);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=fuzzy-download-fll]')]);
  const got = path.join(dir, dl.suggestedFilename());
  await dl.saveAs(got);
  assert.match(dl.suggestedFilename(), /\.fll$/);
  assert.equal(fs.readFileSync(got, 'utf8'), execFileSync(BIN, ['fis', 'convert', fll, '--to', 'fll'], { encoding: 'utf8' }));
  const fcl = path.join(dir, 'tipper.fcl');
  fs.writeFileSync(fcl, 'FUNCTION_BLOCK tipper\nVAR_INPUT\n  service : REAL;\nEND_VAR\nVAR_OUTPUT\n  tip : REAL;\nEND_VAR\nFUZZIFY service\n  RANGE := (0 .. 10);\n  TERM poor := (0, 1) (4, 0);\n  TERM good := (1, 0) (5, 1) (9, 0);\nEND_FUZZIFY\nDEFUZZIFY tip\n  RANGE := (0 .. 30);\n  TERM cheap := (0, 0) (5, 1) (10, 0);\n  TERM average := (10, 0) (15, 1) (20, 0);\n  METHOD : COG;\nEND_DEFUZZIFY\nRULEBLOCK No1\n  RULE 1 : IF service IS poor THEN tip IS cheap;\n  RULE 2 : IF service IS good THEN tip IS average;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n');
  await page.setInputFiles('[data-testid=fuzzy-file]', fcl);
  await page.waitForFunction(() => window.handsim.fuzzy.name === 'tipper.fcl' && window.handsim.fuzzy.valid);
  const d = await page.evaluate(() => window.handsim.fuzzy.desc);
  assert.deepEqual(d.inputs[0].terms.map((t) => [t.name, t.type, t.params]), [['poor', 'linzmf', [0, 4]], ['good', 'trimf', [1, 5, 9]]]);
  assert.deepEqual(errors, []);
});

test('tuner: CMA-ES with rule weights and a chosen miss penalty gives what handsim tune --method cmaes gives; a bad penalty is refused', async () => {
  const { page, errors } = await openFuzzy();
  await page.click('[data-testid=fuzzy-tune-box] summary');
  await page.fill('[data-testid=fuzzy-tune-speeds]', '55');
  await page.fill('[data-testid=fuzzy-tune-budget]', '60');
  await page.fill('[data-testid=fuzzy-tune-seed]', '2');
  await page.selectOption('[data-testid=fuzzy-tune-method]', 'cmaes');
  await page.check('[data-testid=fuzzy-tune-weights]');
  await page.fill('[data-testid=fuzzy-tune-penalty]', '-5');
  await page.click('[data-testid=fuzzy-tune]');
  assert.equal(await page.textContent('[data-testid=fuzzy-tune-status]'), 'the miss penalty must be a number of seconds per metre >= 0, got "-5"');
  await page.fill('[data-testid=fuzzy-tune-penalty]', '20');
  assert.match(await page.textContent('[data-testid=fuzzy-tune-box]'), /plus 20 s per metre of each miss/);
  await page.click('[data-testid=fuzzy-tune]');
  await page.waitForFunction(() => window.handsim.fuzzy.tune.result, null, { timeout: 120000 });
  const r = await page.evaluate(() => window.handsim.fuzzy.tune.result);
  assert.equal(r.evaluations, 60);
  const cli = await cliTune(page, 55, ['--budget', '60', '--seed', '2', '--method', 'cmaes', '--weights', '--miss-penalty', '20']);
  assert.equal(cli.method, 'cmaes');
  assert.equal(r.cost_start, cli.cost_start);
  assert.equal(r.best_cost, cli.cost_best);
  assert.ok(r.best_cost <= r.cost_start, `${r.best_cost} against ${r.cost_start}`);
  assert.deepEqual(errors, []);
});

/** handsim tune's JSON on the page's scenario at `speed` (its time limit scaled as the page scales it). */
async function cliTune(page, speed, args) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'handsim-tune-'));
  const sp = path.join(dir, 's.json');
  const sc = await page.evaluate(() => window.handsim.app.scenario);
  fs.writeFileSync(sp, JSON.stringify(sc));
  const duration = Math.max(sc.duration_s, (sc.duration_s * sc.speed_kmh) / speed);
  const out = path.join(dir, 't.fis');
  return JSON.parse(execFileSync(BIN, ['tune', sp, '--set', `speed_kmh=${speed}`, '--set', `duration_s=${duration}`, '--out', out, ...args], { encoding: 'utf8' }));
}
