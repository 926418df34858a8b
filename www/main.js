// HandSim Web page: wires the worker bridge, the parameter forms, the track editor and
// animation, the plots, runs overlay, share links, export, sweeps, the fuzzy panel and lessons.
// The page computes no physics: every number comes from the worker.
import { SimBridge } from './bridge.js';
import { PlotPanel, CHANNELS, setChannelTable } from './plots.js';
import { RUN_COLORS, RUN_DASHES, UI } from './ui.js';
import { Track } from './track.js';
import { renderParams, getPath, setPath, setSchema, schemaKey, schemaAll, applies } from './params.js';
import { renderKindPicker, chosenKinds, renderTable, compareCsv } from './drivers.js';
import { TestsPanel } from './tests-panel.js';
import { decodeHash, shareUrl } from './share.js';
import { FuzzyPanel } from './fuzzy-panel.js';
import { LESSONS } from './lessons.js';
import uPlot from '../vendor/uPlot.esm.js';

const DEFAULT_PRESET = 'fs-table-5-1-40kmh-2dof';
// ?embed=1: the track, Run, the summary and one plot, for an iframe in a course page
const EMBED = new URLSearchParams(location.search).get('embed') === '1';
if (EMBED) document.body.classList.add('embed');
const MAX_RUNS = 5;
const $ = (id) => document.getElementById(id);

const app = {
  scenario: null,
  runs: [],
  presets: null,
  time: 0,
  playing: false,
  speed: 1,
  fieldErrors: [],
  runCounter: 0,
  debounce: null,
};

function setStatus(text, kind = text) {
  const s = $('status');
  s.textContent = text;
  s.dataset.kind = kind;
  s.classList.toggle('error', kind === 'error');
}
function showError(msg) {
  $('error-box').textContent = msg;
  $('error-box').hidden = !msg;
}

class Run {
  constructor(msg, scenario, n) {
    this.names = msg.names;
    this.columns = msg.columns;
    this.summary = msg.summary;
    this.scenario = scenario;
    this.n = n;
    this.index = new Map(this.names.map((nm, i) => [nm, i]));
    this.color = RUN_COLORS[(n - 1) % RUN_COLORS.length];
    this.dash = RUN_DASHES[(n - 1) % RUN_DASHES.length];
    this.label = `run ${n}`;
  }
  col(name) {
    const i = this.index.get(name);
    return i === undefined ? new Float64Array(0) : this.columns[i];
  }
  get tEnd() {
    const t = this.col('t_s');
    return t.length ? t[t.length - 1] : 0;
  }
}

// ------------------------------------------------------------------ scenario handling
function resolveVehicle(s) {
  if (typeof s.vehicle === 'string') {
    const text = app.presets.vehicles[s.vehicle];
    if (!text) throw new Error(`vehicle: no preset named "${s.vehicle}"`);
    s.vehicle = JSON.parse(text);
  }
  return s;
}

function loadScenario(s, { run = false } = {}) {
  app.scenario = resolveVehicle(structuredClone(s));
  app.baseName = app.scenario.name || 'custom scenario';
  app.edited = new Map();
  $('scenario-name').textContent = app.baseName;
  renderParams($('params'), app.scenario, onParamsChanged, liveSet);
  const pts = app.scenario.manoeuvre?.kind === 'path' ? app.scenario.manoeuvre.points_m : null;
  track.setScenario(pts, app.scenario.vehicle, app.scenario.driver?.hit_radius_m ?? 1);
  track.resetView();
  if (run) runNow();
}

function onParamsChanged(scenario, errors, key) {
  app.fieldErrors = errors;
  // a slider's release commits its value: its late live reply must not draw over the run
  app.dragging = false;
  if (errors.length) {
    setStatus(`fix the parameters: ${errors[0]}`, 'error');
    return;
  }
  // the scenario's name follows the settings: what was changed since it was loaded
  const k = schemaKey(key);
  if (k) {
    const v = getPath(scenario, key);
    app.edited.set(k.label, `${k.label}: ${typeof v === 'boolean' ? (v ? 'on' : 'off') : v ?? 'default'}${k.unit && k.unit !== '-' && typeof v === 'number' ? ' ' + k.unit : ''}`);
    app.scenario.name = `${app.baseName} — changed: ${[...app.edited.values()].join(', ')}`;
    $('scenario-name').textContent = app.scenario.name;
  }
  if (['model', 'manoeuvre.kind', 'vehicle.tyre.kind', 'driver.kind'].includes(key) || schemaKey(key)?.switch) {
    renderParams($('params'), app.scenario, onParamsChanged, liveSet);
    const pts = app.scenario.manoeuvre?.kind === 'path' ? app.scenario.manoeuvre.points_m : null;
    track.setScenario(pts, app.scenario.vehicle, app.scenario.driver?.hit_radius_m ?? 1);
  }
  scheduleRun();
}

function scheduleRun() {
  clearTimeout(app.debounce);
  app.debounce = setTimeout(runNow, 250);
}

async function runNow() {
  clearTimeout(app.debounce);
  if (app.fieldErrors.length) {
    setStatus(`fix the parameters: ${app.fieldErrors[0]}`, 'error');
    return;
  }
  const scenario = structuredClone(app.scenario);
  setStatus('running');
  const t0 = performance.now();
  try {
    const msg = await bridge.run(scenario);
    const tReply = performance.now();
    const run = new Run(msg, scenario, ++app.runCounter);
    app.runs.push(run);
    while (app.runs.length > MAX_RUNS) app.runs.shift();
    relabel();
    showError('');
    const phases = drawRuns();
    let tp = performance.now();
    showSummary(run);
    phases.summary_ms = performance.now() - tp;
    tp = performance.now();
    setTime(app.playing ? 0 : run.tEnd);
    phases.cursor_ms = performance.now() - tp;
    app.lastRunMs = performance.now() - t0; // from the request to the run drawn
    window.handsimStats.runsDrawn += 1;
    window.handsimStats.lastRunMs = msg.worker_ms;
    window.handsimStats.lastDrawMs = performance.now() - tReply;
    // where the time went (printed by tests/e2e/bench.mjs)
    app.lastRunBreakdown = { worker_ms: msg.worker_ms, reply_ms: tReply - t0, draw_ms: performance.now() - tReply, ...phases };
    // the status hook stays "done"; the summary says the run lost control, in words
    setStatus('done');
    $('status-note').textContent = run.summary.lost_control ? '— the car lost control' : '';
  } catch (e) {
    if (e.superseded) return;
    showError(e.message);
    setStatus(e.message, 'error');
  }
}

function flatten(o, prefix = '', out = {}) {
  for (const [k, v] of Object.entries(o ?? {})) {
    const key = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === 'object' && !Array.isArray(v)) flatten(v, key, out);
    else out[key] = Array.isArray(v) ? JSON.stringify(v) : v;
  }
  return out;
}

/** Labels say what differs from the first run shown, in the schema's words: "Speed 45 → 50 km/h". */
function relabel() {
  const base = flatten(app.runs[0]?.scenario);
  app.runs.forEach((r, k) => {
    r.color = RUN_COLORS[k % RUN_COLORS.length];
    r.dash = RUN_DASHES[k % RUN_DASHES.length];
    if (r.driverLabel) {
      r.label = `run ${r.n}: ${r.driverLabel}`;
      return;
    }
    if (k === 0) {
      r.label = `run ${r.n}: ${r.scenario.name || 'scenario'}`;
      return;
    }
    const f = flatten(r.scenario);
    const keys = new Set([...Object.keys(base), ...Object.keys(f)]);
    const diffs = [];
    for (const key of keys) {
      if (key === 'name' || key.startsWith('notes') || key.startsWith('vehicle.notes')) continue;
      if (base[key] !== f[key]) {
        const k = schemaKey(key);
        const name = k ? k.label : key.replace(/^vehicle\./, '');
        const unit = k?.unit && k.unit !== '-' ? ` ${k.unit}` : '';
        diffs.push(key === 'manoeuvre.points_m' ? 'targets moved' : `${name} ${short(base[key])} → ${short(f[key])}${unit}`);
      }
    }
    r.label = `run ${r.n}: ${diffs.length ? diffs.slice(0, 3).join(', ') + (diffs.length > 3 ? ', …' : '') : 'same as run ' + app.runs[0].n}`;
  });
}
function short(v) {
  if (v === undefined) return '—';
  // a fuzzy system given as .fis text: its name
  if (isSystemText(v)) return `${(/Name\s*=\s*'([^']*)'/.exec(v) ?? /Engine:\s*(\S*)/.exec(v) ?? /FUNCTION_BLOCK\s+(\S*)/.exec(v))?.[1] || 'system'} (edited)`;
  const s = String(v);
  return s.length > 18 ? s.slice(0, 16) + '…' : s;
}

/** Draws the runs on the track and the plots, and lists them; returns the time each took. */
function drawRuns() {
  let tp = performance.now();
  track.setRuns(app.runs);
  const phases = { track_ms: performance.now() - tp };
  tp = performance.now();
  plots.setRuns(app.runs);
  phases.plots_ms = performance.now() - tp;
  const legend = $('legend');
  legend.replaceChildren();
  for (const r of app.runs) {
    const li = document.createElement('li');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.borderTop = `${Math.round(3 * UI.scale)}px ${r.dash.length ? (r.dash[0] > 4 ? 'dashed' : 'dotted') : 'solid'} ${r.color}`;
    const txt = document.createElement('span');
    txt.textContent = r === app.reference ? `${r.label} — reference` : r.label;
    if (r === app.reference) li.className = 'reference';
    const pin = document.createElement('button');
    pin.className = 'small';
    pin.dataset.testid = `pin-run-${r.n}`;
    pin.textContent = r === app.reference ? 'unpin' : 'pin';
    pin.title = r === app.reference ? 'Stop comparing with this run' : 'Pin this run as the reference: the summary compares every later run with it';
    pin.setAttribute('aria-label', `${r === app.reference ? 'Unpin' : 'Pin'} run ${r.n} as the reference`);
    pin.onclick = () => {
      app.reference = app.reference === r ? null : r;
      drawRuns();
      const last = app.runs[app.runs.length - 1];
      if (last) showSummary(last);
    };
    const x = document.createElement('button');
    x.textContent = '×';
    x.className = 'small';
    x.title = `Remove ${r.label}`;
    x.setAttribute('aria-label', `Remove run ${r.n}`);
    x.onclick = () => {
      app.runs = app.runs.filter((q) => q !== r);
      if (app.reference === r) app.reference = null;
      relabel();
      drawRuns();
      if (app.runs.length) showSummary(app.runs[app.runs.length - 1]);
    };
    li.append(sw, txt, pin, x);
    legend.append(li);
  }
  $('run-count').textContent = `${app.runs.length} of ${MAX_RUNS} runs shown`;
  describeTrack();
  if (app.runs.length === 1 || !track._viewed) {
    track.resetView();
    track._viewed = true;
  }
  return phases;
}

// what the summary's words mean, for a first-year student (shown on hover)
const GLOSSARY = {
  'Targets hit': 'A target counts as hit when the car passes within the hit radius (1 m unless the scenario says otherwise).',
  'Steer characteristic': 'Understeer: the car needs more steer as it goes faster round the same circle (the front tyres slip more); oversteer: less, and above the critical speed it is unstable; neutral: the same.',
  'Characteristic speed': 'The speed at which an understeering car turns most for a given steer angle (its yaw gain r/δ peaks).',
  'Critical speed': 'The speed above which an oversteering car is unstable: it spins without steering.',
  'Understeer gradient': 'How much more steer (degrees) the car needs per g of lateral acceleration: > 0 understeer, < 0 oversteer.',
  'Steady yaw gain r/δ': 'Yaw rate per radian of road-wheel steer once the car turns steadily.',
  'Max lat. acc.': 'The largest sideways acceleration of the run.',
  'Cross-track error': 'How far the car (its centre of gravity) was from the straight lines through the start and the targets: RMS over the run, and the largest.',
  'Steering rate': 'How fast the steering wheel was turned, RMS over the driver\'s samples: the steering effort. A jumpy driver has a high figure.',
  'Solver': "The integrator's steps and the time the run took in the core.",
};
// what a warning means and what to do about it
const WARNING_HELP = [
  [/^target \d+ .* missed/, 'The car passed farther than the hit radius from this target: slow down, or make the corner gentler.'],
  [/^time limit/, 'The run stopped at its time limit before the last target: raise the time limit, or check that the path can be driven.'],
  [/^lost control/, 'A loss-of-control limit (limits.*) was crossed, and the run ended there.'],
  [/^tyre table clamped/, 'The slip or the load went outside the tyre table, which was then read at its edge: the forces there are guesses.'],
  [/^no steering rule fired/, 'For some samples no rule of the fuzzy system applied, and the output fell back to the middle of its range.'],
  [/^a fuzzy input was outside its range/, 'An input to the fuzzy system went beyond its range: the system answers there, but was not designed for it.'],
];

// the summary's end reasons in words
const END_REASONS = {
  path_completed: 'the last target was passed',
  time_limit: 'the time limit was reached',
  lost_control: 'control was lost',
  solver_failed: 'the solver could not go on',
};

function clearSummary() {
  const el = $('summary');
  el.dataset.summary = '';
  el.replaceChildren();
}

/** The track's text alternative: what a screen reader (or a test) gets instead of the picture. */
function describeTrack() {
  const r = latest();
  const pts = app.scenario?.manoeuvre?.kind === 'path' ? app.scenario.manoeuvre.points_m.length - 1 : 0;
  let text = pts ? `Track with ${pts} targets.` : 'Track of an open-loop manoeuvre.';
  if (r) {
    const s = r.summary;
    text += ` ${app.runs.length} run${app.runs.length > 1 ? 's' : ''} drawn; the latest drove ${s.distance_m.toFixed(1)} m in ${s.time_s.toFixed(2)} s`;
    if (s.targets_total) text += `, hit ${s.targets_reached} of ${s.targets_total} targets${s.targets_skipped ? `, skipped ${s.targets_skipped}` : ''}`;
    text += s.lost_control ? ' and lost control.' : '.';
  }
  $('track').setAttribute('aria-label', text);
}

function showSummary(run) {
  const s = run.summary;
  const el = $('summary');
  el.dataset.summary = JSON.stringify(s);
  const rows = [];
  if (s.targets_total) {
    const skipped = s.targets_skipped ? `, ${s.targets_skipped} skipped (passed before the driver went for them: check the path)` : '';
    rows.push(['Targets hit', `${s.targets_reached} of ${s.targets_total}${skipped}${s.completed ? ' (completed)' : ''}`]);
    rows.push(['Misses (m)', s.miss_m.map((m) => m.toFixed(2)).join(', ')]);
  }
  rows.push(['Time', `${s.time_s.toFixed(2)} s (${END_REASONS[s.end_reason] ?? s.end_reason.replace('_', ' ')})`]);
  rows.push(['Distance driven', `${s.distance_m.toFixed(2)} m`]);
  rows.push(['Lost control', s.lost_control ? 'yes: no steady-state figures (see the warnings for why)' : 'no']);
  if (!s.lost_control && s.yaw_rate_ss_degps !== undefined) rows.push(['Steady yaw rate', `${s.yaw_rate_ss_degps.toFixed(3)} deg/s`]);
  if (!s.lost_control && s.lat_acc_ss_mps2 !== undefined) rows.push(['Steady lat. acc.', `${s.lat_acc_ss_mps2.toFixed(3)} m/s²`]);
  if (!s.lost_control && s.yaw_gain_ss_per_s !== undefined) rows.push(['Steady yaw gain r/δ', `${s.yaw_gain_ss_per_s.toFixed(3)} 1/s`]);
  if (!s.lost_control && s.understeer_gradient_deg_per_g !== undefined) rows.push(['Understeer gradient', `${s.understeer_gradient_deg_per_g.toFixed(3)} deg/g`]);
  rows.push(['Steer characteristic', `${s.steer_characteristic} (linear K ${s.understeer_gradient_linear_deg_per_g.toFixed(3)} deg/g)`]);
  if (s.characteristic_speed_kmh) rows.push(['Characteristic speed', `${s.characteristic_speed_kmh.toFixed(1)} km/h`]);
  if (s.critical_speed_kmh) rows.push(['Critical speed', `${s.critical_speed_kmh.toFixed(1)} km/h`]);
  if (s.cross_track_rms_m !== undefined) rows.push(['Cross-track error', `${s.cross_track_rms_m.toFixed(2)} m RMS, ${s.cross_track_max_m.toFixed(2)} m max`]);
  if (s.steer_rate_rms_degps !== undefined) rows.push(['Steering rate', `${s.steer_rate_rms_degps.toFixed(0)} deg/s RMS`]);
  rows.push(['Max lat. acc.', `${s.max_lat_acc_mps2.toFixed(2)} m/s²`]);
  if (s.max_roll_deg) rows.push(['Max roll', `${s.max_roll_deg.toFixed(2)} deg`]);
  if (s.max_brake_pressure_mpa !== undefined) rows.push(['Max brake pressure', `${s.max_brake_pressure_mpa.toFixed(2)} MPa`]);
  rows.push(['Solver', `${s.solver.steps} steps, ${s.solver.run_time_ms.toFixed(1)} ms`]);
  const tbl = document.createElement('table');
  for (const [k, v] of rows) {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.textContent = k;
    if (GLOSSARY[k]) th.title = GLOSSARY[k];
    const td = document.createElement('td');
    td.textContent = v;
    tr.append(th, td);
    tbl.append(tr);
  }
  const warn = document.createElement('ul');
  warn.className = 'warnings';
  for (const w of s.warnings) {
    const li = document.createElement('li');
    li.textContent = w;
    const help = WARNING_HELP.find(([re]) => re.test(w));
    if (help) li.title = help[1];
    warn.append(li);
  }
  el.replaceChildren(tbl, warn);
  if (app.reference && app.reference !== run && app.runs.includes(app.reference)) el.prepend(referenceTable(run.summary, app.reference));
}

/** This run's figures beside the pinned reference's, with the differences. */
function referenceTable(s, ref) {
  const r = ref.summary;
  const worst = (q) => (q.miss_m?.length ? Math.max(...q.miss_m) : undefined);
  const rows = [
    ['Time', 's', s.time_s, r.time_s, 2],
    ['Distance driven', 'm', s.distance_m, r.distance_m, 2],
    ['Targets hit', '', s.targets_total ? s.targets_reached : undefined, r.targets_total ? r.targets_reached : undefined, 0],
    ['Worst miss', 'm', worst(s), worst(r), 2],
    ['Peak yaw rate', 'deg/s', s.max_yaw_rate_degps, r.max_yaw_rate_degps, 2],
    ['Peak lat. acc.', 'm/s²', s.max_lat_acc_mps2, r.max_lat_acc_mps2, 2],
  ].filter((q) => q[2] !== undefined && q[3] !== undefined);
  const t = document.createElement('table');
  t.className = 'reference-diff';
  t.dataset.testid = 'reference-diff';
  const head = document.createElement('tr');
  for (const h of ['', 'this run', `reference (run ${ref.n})`, 'difference']) {
    const th = document.createElement('th');
    th.textContent = h;
    head.append(th);
  }
  t.append(head);
  for (const [name, unit, a, b, d] of rows) {
    const tr = document.createElement('tr');
    const diff = a - b;
    tr.dataset.key = name;
    tr.dataset.diff = String(diff);
    const cells = [unit ? `${name} (${unit})` : name, a.toFixed(d), b.toFixed(d), `${diff > 0 ? '+' : ''}${diff.toFixed(d)}`];
    cells.forEach((c, i) => {
      const td = document.createElement(i ? 'td' : 'th');
      td.textContent = c;
      tr.append(td);
    });
    t.append(tr);
  }
  return t;
}

// ------------------------------------------------------------------ animation
function latest() {
  return app.runs[app.runs.length - 1];
}
function setTime(t) {
  const r = latest();
  const tEnd = r ? r.tEnd : 0;
  app.time = Math.max(0, Math.min(tEnd, t));
  track.setTime(app.time);
  plots.setTime(app.time);
  $('scrub').max = tEnd;
  $('scrub').value = app.time;
  $('time-label').textContent = `${app.time.toFixed(2)} / ${tEnd.toFixed(2)} s`;
  if (r && fuzzy && !$('view-fuzzy').hidden) {
    const i = Math.round(app.time / (r.col('t_s')[1] - r.col('t_s')[0] || 0.01));
    const v = {};
    const map = { Error1: 'error1_deg', Error2: 'error2_deg', Distance: 'distance_to_target_m', Speed: 'speed_kmh' };
    for (const [k, c] of Object.entries(map)) if (r.index.has(c)) v[k] = r.col(c)[i];
    fuzzy.followInputs(v);
  }
}
let lastFrame = 0;
function frame(ts) {
  if (!app.playing) return;
  const dt = lastFrame ? (ts - lastFrame) / 1000 : 0;
  lastFrame = ts;
  const r = latest();
  if (!r) return;
  setTime(app.time + dt * app.speed);
  if (app.time >= r.tEnd) {
    app.playing = false;
    $('play').textContent = '▶ Play';
    return;
  }
  requestAnimationFrame(frame);
}
function togglePlay() {
  const r = latest();
  if (!r) return;
  app.playing = !app.playing;
  $('play').textContent = app.playing ? '❚❚ Pause' : '▶ Play';
  if (app.playing) {
    if (app.time >= r.tEnd) app.time = 0;
    lastFrame = 0;
    requestAnimationFrame(frame);
  }
}

// ------------------------------------------------------------------ export, share, files
function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
function exportCsv() {
  const r = latest();
  if (!r) return setStatus('run a scenario first', 'error');
  const n = r.col('t_s').length;
  const lines = [r.names.join(',')];
  for (let i = 0; i < n; i++) lines.push(r.columns.map((c) => String(c[i])).join(','));
  download('handsim-run.csv', lines.join('\n') + '\n', 'text/csv');
}
function exportJson() {
  const r = latest();
  download('handsim-run.json', JSON.stringify({ scenario: r ? r.scenario : app.scenario, summary: r?.summary ?? null }, null, 2), 'application/json');
}
function exportPng() {
  const a = document.createElement('a');
  a.href = track.toPng();
  a.download = 'handsim-track.png';
  a.click();
}
async function share() {
  const url = await shareUrl(app.scenario);
  const out = $('share-link');
  out.value = url;
  out.hidden = false;
  // the same scenario as an iframe for a course page (Moodle, Canvas)
  const u = new URL(url);
  u.searchParams.set('embed', '1');
  const frame = $('share-embed');
  frame.value = `<iframe src="${u.href}" width="900" height="560" title="HandSim Web: ${(app.scenario.name || 'scenario').replace(/"/g, '&quot;')}" style="border:1px solid #ccc"></iframe>`;
  frame.hidden = false;
  out.select();
  try {
    await navigator.clipboard.writeText(url);
    setStatus('done', 'done');
    $('share-note').textContent = 'Link copied to the clipboard.';
  } catch {
    $('share-note').textContent = 'Copy the link from the box.';
  }
  history.replaceState(null, '', url);
}

function fileLoader(input, apply) {
  input.onchange = async () => {
    const f = input.files?.[0];
    if (!f) return;
    try {
      apply(await f.text(), f.name);
      renderParams($('params'), app.scenario, onParamsChanged, liveSet);
      runNow();
    } catch (e) {
      showError(`${f.name}: ${e.message}`);
      setStatus(`${f.name}: ${e.message}`, 'error');
    }
    input.value = '';
  };
}

// ------------------------------------------------------------------ sweep view
// The runs of a sweep are independent: they go to the page's worker and up to 3 more (one per
// further core, made at the first sweep), the values dealt round-robin so that a speed sweep's
// slow low speeds are spread over all; the rows come back in the order of the values.
let sweepHelpers = null;
/** The page's workers: the main one and up to three helpers (one per further core). */
function pageWorkers() {
  if (!sweepHelpers) {
    const extra = Math.max(0, Math.min(3, (navigator.hardwareConcurrency || 2) - 1));
    sweepHelpers = Array.from({ length: extra }, () => new SimBridge());
  }
  return [bridge, ...sweepHelpers];
}

async function sweepOnWorkers(scenarioText, key, values, onProgress = () => {}) {
  const bridges = pageWorkers().slice(0, Math.max(1, values.length));
  const k = bridges.length;
  const parts = bridges.map((_, w) => values.filter((_, i) => i % k === w));
  const done = new Array(k).fill(0);
  const results = await Promise.all(
    bridges.map((b, w) =>
      b.request('sweep', { scenario: scenarioText, key, values: parts[w] }, {
        onProgress: (p) => {
          done[w] = p * parts[w].length;
          onProgress(done.reduce((a, c) => a + c, 0) / values.length);
        },
      }),
    ),
  );
  return { rows: values.map((_, i) => results[i % k].rows[Math.floor(i / k)]), workers: k };
}

/** The sweep's parameter list: every numeric key of the form that applies to this scenario, by label. */
function fillSweepKeys() {
  const list = $('sweep-keys');
  list.replaceChildren();
  for (const [key, k] of Object.entries(schemaAll())) {
    if ((k.type !== 'number' && k.type !== 'integer') || key.includes('[') || !applies(k, app.scenario)) continue;
    const o = document.createElement('option');
    o.value = key;
    o.label = `${k.label}${k.unit && k.unit !== '-' ? ` (${k.unit})` : ''} — ${k.group}`;
    list.append(o);
  }
  showSweepKeyLabel();
}
function showSweepKeyLabel() {
  const k = schemaKey($('sweep-key').value.trim());
  $('sweep-key-label').textContent = k ? `${k.label}${k.unit && k.unit !== '-' ? ` (${k.unit})` : ''}` : 'not a scenario key';
}
/** A speed range that shows what the scenario is about: a path up to 60 km/h, an open-loop
 * understeering car past its characteristic speed (1.5×), where the yaw gain peaks. */
function defaultSweepRange() {
  if ($('sweep-key').value.trim() !== 'speed_kmh') return;
  const vchar = latest()?.summary?.characteristic_speed_kmh;
  const top = app.scenario.manoeuvre?.kind !== 'path' && vchar ? Math.min(400, Math.ceil((1.5 * vchar) / 10) * 10) : 60;
  $('sweep-start').value = 10;
  $('sweep-stop').value = top;
  $('sweep-step').value = top > 100 ? 10 : 5;
}

// ------------------------------------------------------------------ drivers
/** The scenario with every chosen driver: the runs replace the overlaid ones, one per driver. */
async function runCompare() {
  if (app.scenario.manoeuvre?.kind !== 'path') return setStatus('compare drivers: the manoeuvre must be a path (drivers steer through targets)', 'error');
  if (app.fieldErrors.length) return setStatus(`fix the parameters: ${app.fieldErrors[0]}`, 'error');
  const kinds = chosenKinds($('compare-kinds'));
  if (!kinds.length) return setStatus('compare drivers: tick at least one driver', 'error');
  const bar = $('compare-progress');
  bar.value = 0;
  setStatus('running');
  try {
    const res = await bridge.request('compare', { scenario: JSON.stringify(app.scenario), kinds }, { onProgress: (p) => (bar.value = p) });
    bar.value = 1;
    const labels = new Map(schemaKey('driver.kind').options.map((o) => [o.value, o.label]));
    app.runs = res.runs.map((r) => {
      const run = new Run(r, JSON.parse(r.scenario), ++app.runCounter);
      run.driverLabel = labels.get(r.kind) ?? r.kind;
      run.kind = r.kind;
      return run;
    });
    relabel();
    showError('');
    drawRuns();
    showSummary(latest());
    setTime(latest().tEnd);
    window.handsimStats.runsDrawn += app.runs.length;
    app.compareRows = app.runs.map((r) => ({ kind: r.kind, label: r.driverLabel, color: r.color, dash: r.dash, summary: r.summary }));
    renderTable($('compare-out'), app.compareRows);
    $('compare-csv').disabled = false;
    setStatus('done');
  } catch (e) {
    showError(e.message);
    setStatus(e.message, 'error');
  }
}

async function runSweep() {
  const key = $('sweep-key').value.trim();
  const a = Number($('sweep-start').value);
  const b = Number($('sweep-stop').value);
  const st = Number($('sweep-step').value);
  if (!key || !Number.isFinite(a) || !Number.isFinite(b) || !(st > 0) || b < a) return setStatus('sweep: give a key and start ≤ stop with step > 0', 'error');
  const values = [];
  for (let v = a; v <= b + 1e-9; v += st) values.push(Math.round(v * 1e6) / 1e6);
  if (values.length > 200) return setStatus('sweep: at most 200 runs', 'error');
  const bar = $('sweep-progress');
  bar.value = 0;
  $('sweep-errors').replaceChildren();
  setStatus('running');
  const t0 = performance.now();
  try {
    const res = await sweepOnWorkers(JSON.stringify(app.scenario), key, values, (p) => (bar.value = p));
    bar.value = 1;
    drawSweep(key, res.rows);
    // what the sweep drew, for tests and a look from the console
    window.handsim.lastSweep = { key, rows: res.rows };
    const scaled = key === 'speed_kmh' && app.scenario.manoeuvre?.kind === 'path' ? ' (time limit scaled with 1/speed)' : '';
    const on = res.workers > 1 ? ` on ${res.workers} workers` : '';
    $('sweep-time').textContent = `${values.length} runs in ${(performance.now() - t0).toFixed(0)} ms${on}${scaled}`;
    // every point that failed keeps its message, with the core's words
    const errs = res.rows.filter((r) => r.error);
    for (const r of errs) {
      const li = document.createElement('li');
      li.textContent = `${key} = ${r.value}: ${r.error}`;
      $('sweep-errors').append(li);
    }
    if (errs.length === res.rows.length) setStatus(`sweep: every run failed: ${errs[0].error}`, 'error');
    else if (errs.length) setStatus(`done (${errs.length} of ${res.rows.length} runs failed; see the list)`, 'done');
    else setStatus('done');
  } catch (e) {
    setStatus(e.message, 'error');
  }
}
let sweepPlots = [];
function drawSweep(key, rows) {
  const k = schemaKey(key);
  const keyLabel = k ? `${k.label}${k.unit && k.unit !== '-' ? ` (${k.unit})` : ''}` : key;
  const box = $('sweep-plots');
  sweepPlots.forEach((p) => p.destroy());
  sweepPlots = [];
  box.replaceChildren();
  const x = rows.map((r) => r.value);
  const pick = (f) => rows.map((r) => (r.summary ? f(r.summary) : null));
  const path = rows.some((r) => r.summary?.targets_total > 0);
  const sets = path
    ? [
        ['Time to complete (s)', pick((s) => s.time_s)],
        ['Distance driven (m)', pick((s) => s.distance_m)],
        ['Largest miss (m)', pick((s) => Math.max(...s.miss_m))],
        ['Targets hit', pick((s) => s.targets_reached)],
      ]
    : [
        ['Yaw gain r/δ (1/s)', pick((s) => s.yaw_gain_ss_per_s ?? null)],
        ['Steady lateral acceleration (m/s²)', pick((s) => s.lat_acc_ss_mps2 ?? null)],
        ['Understeer gradient (deg/g)', pick((s) => s.understeer_gradient_deg_per_g ?? null)],
        ['Max sideslip (deg)', pick((s) => s.max_sideslip_deg)],
      ];
  // the yaw gain beside the linear bicycle's U / (L + K U²), from the core's summary
  const linear = path ? null : pick((s) => s.yaw_gain_linear_per_s ?? null);
  const withTheory = linear?.some((v) => v !== null) && $('sweep-theory').checked;
  for (const [label, y] of sets) {
    const cell = document.createElement('div');
    cell.className = 'plot-cell';
    box.append(cell);
    const r = cell.getBoundingClientRect();
    const theory = withTheory && label.startsWith('Yaw gain');
    const series = [{ label: keyLabel }, { label, stroke: RUN_COLORS[0], width: 2, points: { show: true, size: 6 } }];
    if (theory) series.push({ label: 'linear theory U / (L + K U²)', stroke: '#495057', dash: [5, 4], width: 1.5, points: { show: false } });
    sweepPlots.push(new uPlot({
      width: Math.max(220, r.width), height: 200, legend: { show: theory },
      // a flat series still gets an axis that reads (uPlot gives a zero-height range ticks that all show the same number)
      scales: { x: { time: false }, y: { range: (u, lo, hi) => (hi - lo > 1e-3 * Math.max(1e-9, Math.abs(hi)) ? [lo, hi] : [lo - Math.max(1e-3, Math.abs(lo) * 0.05), hi + Math.max(1e-3, Math.abs(hi) * 0.05)]) } },
      series,
      axes: [{ label: keyLabel, size: 40 }, { label, size: 64 }],
    }, theory ? [x, y, linear] : [x, y], cell));
  }
}

// ------------------------------------------------------------------ lessons
function showLesson(id) {
  const l = LESSONS.find((q) => q.id === id);
  if (!l) return;
  const box = $('lesson');
  box.replaceChildren();
  const det = document.createElement('details');
  det.open = true;
  const sum = document.createElement('summary');
  sum.textContent = l.title;
  const ol = document.createElement('ol');
  l.steps.forEach((st, i) => {
    const li = document.createElement('li');
    const p = document.createElement('p');
    p.textContent = st.text + ' ';
    const b = document.createElement('button');
    b.className = 'small';
    b.textContent = 'Set this up';
    b.dataset.testid = `lesson-setup-${i + 1}`;
    b.onclick = () => setupStep(st);
    p.append(b);
    const see = document.createElement('p');
    see.className = 'lesson-see';
    see.textContent = `What you should see: ${st.see}`;
    li.append(p, see);
    ol.append(li);
  });
  const more = document.createElement('p');
  more.className = 'note';
  more.textContent = `Read more: ${l.readMore}`;
  const close = document.createElement('button');
  close.className = 'small';
  close.textContent = 'Close lesson';
  close.onclick = () => (box.hidden = true);
  det.append(sum, ol, more, close);
  box.append(det);
  box.hidden = false;
  return setupStep(l.steps[0]);
}

/** A lesson step's set-up: its preset with its keys set, its plots and view, then the run (and sweep). */
async function setupStep(st) {
  app.stepDone = false;
  try {
    await setupStepNow(st);
  } finally {
    app.stepDone = true;
  }
}
async function setupStepNow(st) {
  const s = st.setup;
  app.runs = [];
  app.runCounter = 0;
  clearSummary();
  drawRuns();
  const sc = JSON.parse(app.presets.scenarios[s.preset]);
  $('preset').value = s.preset;
  loadScenario(sc);
  const changed = [];
  for (const [key, v] of Object.entries(s.set ?? {})) {
    setPath(app.scenario, key, v);
    const k = schemaKey(key);
    const shown = typeof v === 'boolean' ? (v ? 'on' : 'off') : Array.isArray(v) ? JSON.stringify(v) : v;
    changed.push(k ? `${k.label}: ${shown}${k.unit && k.unit !== '-' ? ' ' + k.unit : ''}` : key.startsWith('manoeuvre.points_m') ? 'a target moved' : key);
  }
  if (changed.length) app.scenario.name = `${sc.name} — changed: ${changed.join(', ')}`;
  loadScenario(app.scenario);
  if (s.plots) {
    plots.choices = s.plots.slice(0, 4);
    plots.means = new Set(s.means ?? []);
    plots.availKey = null;
  }
  plots.xKey = $('plot-x').value = s.plotX ?? 't_s';
  showView(s.view ?? 'plots');
  if (s.compareWith) {
    // first the run to compare with: the step's scenario with these keys
    const main = structuredClone(app.scenario);
    for (const [key, v] of Object.entries(s.compareWith)) setPath(app.scenario, key, v);
    await runNow();
    app.scenario = main;
  }
  await runNow();
  if (s.view === 'fuzzy') {
    await app.fuzzyLoad;
    await loadScenarioSystem();
  }
  if (s.tune) {
    const t = fuzzy.tune;
    t.root.open = true;
    t.speeds.value = s.tune.speeds;
    t.budget.value = s.tune.budget;
    t.seed.value = s.tune.seed;
    if (s.tune.method) t.method.value = s.tune.method;
    await t.run();
  }
  if (s.openTuned) await fuzzy.tune.open();
  if (s.drive) await fuzzy.drive();
  if (s.compare) await runCompare();
  if (s.test) {
    app.testsPanel.pick.value = s.test;
    app.testsPanel.esc.box.checked = !!s.esc;
    await app.testsPanel.runOne(s.test);
  }
  if (s.sweep) {
    const vchar = latest()?.summary?.characteristic_speed_kmh;
    const to = s.sweep.to === 'characteristic' ? Math.ceil((1.5 * vchar) / s.sweep.step) * s.sweep.step : s.sweep.to;
    $('sweep-key').value = s.sweep.key;
    $('sweep-start').value = s.sweep.from;
    $('sweep-stop').value = to;
    $('sweep-step').value = s.sweep.step;
    showSweepKeyLabel();
    await runSweep();
  }
}

// ------------------------------------------------------------------ views
function showView(name) {
  for (const v of VIEWS) {
    $(`view-${v}`).hidden = v !== name;
    $(`tab-${v}`).setAttribute('aria-selected', String(v === name));
    $(`tab-${v}`).tabIndex = v === name ? 0 : -1;
  }
  if (name === 'plots') plots.resize();
  if (name === 'tests' && !app.testsPanel) {
    app.testsPanel = new TestsPanel($('view-tests'), bridge, { tests: app.tests, scenario: () => app.scenario, status: setStatus, workers: pageWorkers });
  }
  if (name === 'drivers' && !$('compare-kinds').querySelector('input')) {
    const legend = $('compare-kinds').querySelector('legend');
    renderKindPicker($('compare-kinds'), schemaKey('driver.kind'));
    $('compare-kinds').prepend(legend);
  }
  if (name === 'sweep') {
    fillSweepKeys();
    defaultSweepRange();
  }
  if (name === 'fuzzy' && !fuzzy.desc && !app.fuzzyLoad) loadScenarioSystem();
}

/** Whether driver.fis holds a system's text (.fis, FLL or FCL) rather than a preset's name. */
function isSystemText(v) {
  return typeof v === 'string' && /\[System\]|^\s*Engine:|FUNCTION_BLOCK/.test(v);
}

/** The Fuzzy panel shows the scenario's system, or the core's default for its model. */
function loadScenarioSystem() {
  const byModel = schemaKey('driver.fis').default_by_model;
  const fallback = byModel[app.scenario.model] ?? Object.values(byModel)[0];
  const fisName = app.scenario.driver?.fis ?? fallback;
  const text = app.presets.fis[fisName] ?? (isSystemText(fisName) ? fisName : app.presets.fis[fallback]);
  fuzzy.pick.value = app.presets.fis[fisName] ? fisName : fallback;
  app.fuzzyLoad = fuzzy.load(text, fuzzy.pick.value);
  return app.fuzzyLoad;
}

// ------------------------------------------------------------------ boot
const bridge = new SimBridge({
  onStatus: (e) => {
    if (e.kind === 'crash') {
      showError(e.message + ' — restarting it.');
      setStatus(e.message, 'error');
    } else if (e.kind === 'restarted') setStatus('ready');
  },
});
const track = new Track($('track'), {
  onPointsChanged: (pts) => {
    // a drop is one deliberate edit: run at once (typing in the forms is debounced instead)
    app.scenario.manoeuvre.points_m = pts;
    app.dragging = false;
    runNow();
  },
  onPointsDragging: (pts) => liveRun(pts),
});

/** While a target is dragged: the scenario re-runs with the target where the pointer is, and the
 * track redraws that path and its misses (a newer position supersedes a queued run; the running
 * one finishes). The plots and the summary follow on release. */
function liveRun(pts) {
  const sc = structuredClone(app.scenario);
  sc.manoeuvre.points_m = pts.map((p) => [...p]);
  return liveRunScenario(sc);
}

/** While a slider moves: the scenario re-runs with the slider's value, as a drag does. */
function liveSet(key, value) {
  const sc = structuredClone(app.scenario);
  setPath(sc, key, value);
  return liveRunScenario(sc);
}

/** A path-only run drawn on the track beside the runs, in the next run's colour, not kept. */
function drawBeside(msg, sc, label) {
  const r = new Run(msg, sc, app.runCounter + 1);
  r.label = label;
  r.color = RUN_COLORS[app.runs.length % RUN_COLORS.length];
  r.dash = [];
  track.setRuns([...app.runs, r]);
}

/** The scenario with `text` as the Fuzzy Pilot's system (driver.fis). */
function withSystem(sc, text) {
  sc.driver = { ...(sc.driver ?? {}), fis: text };
  return sc;
}

async function liveRunScenario(sc) {
  app.dragging = true;
  try {
    const t0 = performance.now();
    const msg = await bridge.run(sc, { path: true });
    if (!app.dragging) return; // released meanwhile: the drop's run draws
    const tReply = performance.now();
    drawBeside(msg, sc, 'live');
    window.handsimStats.runsDrawn += 1;
    window.handsimStats.lastRunMs = msg.worker_ms;
    window.handsimStats.lastDrawMs = performance.now() - tReply;
    app.lastLiveMs = performance.now() - t0;
    // move (or slide) to path drawn, for the benchmark
    (app.liveLatencies ??= []).push(app.lastLiveMs);
  } catch (e) {
    if (!e.superseded) setStatus(e.message, 'error');
  }
}
/** Whether the scenario is a path driven by the Fuzzy Pilot (what an edited system drives). */
function drivenByFuzzyPilot(sc) {
  return sc.manoeuvre?.kind === 'path' && (sc.driver?.kind ?? 'fuzzy_pilot') === 'fuzzy_pilot';
}

/** The Fuzzy panel's Drive: the scenario again with the panel's system as driver.fis, beside
 * the run before it (made first if there is none). */
async function driveWithSystem(text, name) {
  if (!drivenByFuzzyPilot(app.scenario)) {
    setStatus('Drive with this system needs a path scenario driven by the Fuzzy Pilot: pick a Fuzzy Pilot scenario, or set Manoeuvre to "Drive through targets" and Driver to Fuzzy Pilot', 'error');
    return;
  }
  if (!app.runs.length) await runNow();
  withSystem(app.scenario, text);
  app.edited.set('Fuzzy system', `Fuzzy system: ${name} (edited)`);
  app.scenario.name = `${app.baseName} — changed: ${[...app.edited.values()].join(', ')}`;
  $('scenario-name').textContent = app.scenario.name;
  renderParams($('params'), app.scenario, onParamsChanged, liveSet);
  await runNow();
}

/** A tuning's best system so far, driven and drawn on the track beside the runs. */
async function showTunedBest(text) {
  const sc = withSystem(structuredClone(app.scenario), text);
  try {
    const msg = await bridge.run(sc, { path: true });
    drawBeside(msg, sc, 'tuning: best so far');
    app.tunedBest = msg.summary;
  } catch (e) {
    if (!e.superseded) setStatus(e.message, 'error');
  }
}

const plots = new PlotPanel($('plots'), { onScrub: (t) => setTime(t) });
let fuzzy = null;

async function boot() {
  setStatus('loading', 'running');
  try {
    await bridge.ready;
    const core = await bridge.request('presets', {});
    app.presets = core.presets;
    app.pilotVariables = core.pilotVariables;
    app.tests = core.tests;
    app.fisOptions = core.fisOptions;
    app.tuneOptions = core.tuneOptions;
    setSchema(core.schema);
    plots.defaultMaxBrake = core.schema['vehicle.max_brake_pressure_mpa'].default;
    setChannelTable(core.channels);
  } catch (e) {
    setStatus(`the simulation core failed to load: ${e.message}`, 'error');
    showError(`The simulation core failed to load: ${e.message}`);
    return;
  }
  const presets = app.presets;
  const sel = $('preset');
  const groups = [
    ['Fuzzy Pilot — Formula Student (Table 5.1/5.2)', (n) => n.startsWith('fs-')],
    ['Fuzzy Pilot — passenger car (B1)', (n) => n.startsWith('b1-')],
    ['Yaw control (ch. 7)', (n) => n.startsWith('yaw-') || n.startsWith('b2-')],
    ['Car-201 suspension (ch. 6)', (n) => n.startsWith('car-201')],
    ['Open loop and other', () => true],
  ];
  const used = new Set();
  for (const [title, f] of groups) {
    const og = document.createElement('optgroup');
    og.label = title;
    for (const n of Object.keys(presets.scenarios).sort()) {
      if (used.has(n) || !f(n)) continue;
      used.add(n);
      const o = document.createElement('option');
      o.value = n;
      o.textContent = JSON.parse(presets.scenarios[n]).name || n;
      og.append(o);
    }
    sel.append(og);
  }
  sel.onchange = () => {
    if (!presets.scenarios[sel.value]) return;
    app.runs = [];
    app.runCounter = 0;
    clearSummary();
    drawRuns();
    loadScenario(JSON.parse(presets.scenarios[sel.value]));
    setStatus('ready');
  };
  const ls = $('lessons');
  for (const l of LESSONS) {
    const o = document.createElement('option');
    o.value = l.id;
    o.textContent = l.title;
    ls.append(o);
  }
  ls.onchange = () => {
    showLesson(ls.value);
    ls.value = '';
  };
  fuzzy = new FuzzyPanel($('view-fuzzy'), bridge, {
    presets: { ...presets.fis },
    variables: app.pilotVariables,
    options: app.fisOptions,
    tuneOptions: app.tuneOptions,
    host: { drive: driveWithSystem, scenario: () => structuredClone(app.scenario), workers: pageWorkers, showBest: showTunedBest },
  });

  fileLoader($('load-vehicle'), (text) => {
    const v = JSON.parse(text);
    if (typeof v !== 'object' || Array.isArray(v)) throw new Error('a vehicle file holds one JSON object');
    app.scenario.vehicle = v;
  });
  fileLoader($('load-tyre'), (text) => {
    app.scenario.vehicle.tyre = { kind: 'table', table: JSON.parse(text) };
  });
  fileLoader($('load-fis'), (text) => {
    if (app.scenario.manoeuvre?.kind !== 'path') throw new Error('a driver .fis is used by path scenarios only');
    withSystem(app.scenario, text);
  });
  fileLoader($('load-scenario'), (text) => {
    app.runs = [];
    loadScenario(JSON.parse(text));
  });

  const fromLink = await decodeHash(location.hash);
  if (fromLink.scenario) {
    // a link that decodes but is not a valid scenario: the core's words, and the default scenario
    const invalid = (await bridge.request('validate', { scenario: JSON.stringify(fromLink.scenario) })).error;
    if (invalid) {
      fromLink.error = `The link's scenario cannot be used:\n${invalid}\n`;
      delete fromLink.scenario;
    }
  }
  if (fromLink.scenario) {
    try {
      const o = document.createElement('option');
      o.value = '';
      o.textContent = '— scenario from the link —';
      sel.prepend(o);
      sel.value = '';
      loadScenario(fromLink.scenario, { run: true });
      return;
    } catch (e) {
      fromLink.error = `The link's scenario cannot be used: ${e.message}`;
    }
  }
  sel.value = DEFAULT_PRESET;
  loadScenario(JSON.parse(presets.scenarios[DEFAULT_PRESET]));
  if (fromLink.error) {
    showError(`${fromLink.error} The default scenario is shown instead.`);
    setStatus(fromLink.error, 'error');
  } else setStatus('ready');
}

/** Projector mode: one scale for the page's text and the drawings' text, lines and car. */
function setDisplay(scale) {
  UI.scale = scale;
  UI.projector = scale > 1;
  document.documentElement.style.fontSize = `${13 * scale}px`;
  document.body.classList.toggle('projector', UI.projector);
  plots.availKey = null;
  plots.render();
  track.resize?.();
  track.draw();
  drawRuns();
}

$('run').onclick = runNow;
$('plot-x').onchange = () => {
  plots.xKey = $('plot-x').value;
  plots.render();
};
$('display').onchange = () => setDisplay(Number($('display').value));
$('share').onclick = share;
$('export-csv').onclick = exportCsv;
$('export-json').onclick = exportJson;
$('export-png').onclick = exportPng;
$('reset-view').onclick = () => track.resetView();
$('play').onclick = togglePlay;
$('scrub').oninput = () => setTime(Number($('scrub').value));
$('speed').onchange = () => (app.speed = Number($('speed').value));
$('sweep-run').onclick = runSweep;
$('sweep-theory').onchange = () => window.handsim.lastSweep && drawSweep(window.handsim.lastSweep.key, window.handsim.lastSweep.rows);
$('sweep-key').oninput = showSweepKeyLabel;
$('clear-runs').onclick = () => {
  app.runs = [];
  app.reference = null;
  app.runCounter = 0;
  drawRuns();
  clearSummary();
};
$('compare-run').onclick = runCompare;
$('compare-csv').onclick = () => app.compareRows && download('handsim-compare.csv', compareCsv(app.compareRows), 'text/csv');
const VIEWS = ['plots', 'fuzzy', 'sweep', 'drivers', 'tests'];
for (const v of VIEWS) $(`tab-${v}`).onclick = () => showView(v);
// the ARIA tab pattern: arrows move between the tabs (and select), Home and End go to the ends
document.querySelector('.tabs').addEventListener('keydown', (e) => {
  const at = VIEWS.findIndex((v) => $(`tab-${v}`) === document.activeElement);
  if (at < 0) return;
  const to = { ArrowRight: at + 1, ArrowLeft: at - 1, Home: 0, End: VIEWS.length - 1 }[e.key];
  if (to === undefined) return;
  e.preventDefault();
  const v = VIEWS[(to + VIEWS.length) % VIEWS.length];
  showView(v);
  $(`tab-${v}`).focus();
});
window.addEventListener('hashchange', async () => {
  const d = await decodeHash(location.hash);
  if (d.scenario) loadScenario(d.scenario, { run: true });
});
window.addEventListener('resize', () => plots.resize());
document.addEventListener('keydown', (e) => {
  if (e.target.closest('input, select, textarea, canvas')) return;
  if (e.key === ' ') {
    e.preventDefault();
    togglePlay();
  }
});
// the page hooks of ../shared/interfaces.md: runs drawn on the track and the last one's times,
// and a track point's client coordinates (for a test that drags a target)
window.handsimStats = { runsDrawn: 0, lastRunMs: null, lastDrawMs: null };
window.handsimTrack = {
  toScreen(x_m, y_m) {
    const [x, y] = track.toScreen([x_m, y_m]);
    const r = $('track').getBoundingClientRect();
    return { x: r.left + x, y: r.top + y };
  },
};
window.handsim = { app, bridge, track, plots, CHANNELS, get fuzzy() { return fuzzy; }, get sweepPlots() { return sweepPlots; }, getPath, sweepOnWorkers, LESSONS, showLesson, setupStep, showView };
boot();
// works offline after one visit (a failure to register costs nothing but that)
if ('serviceWorker' in navigator) navigator.serviceWorker.register('sw.js').catch(() => {});
