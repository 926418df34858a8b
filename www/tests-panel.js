// The Tests tab: the standard handling tests (`handsim test`, in the core) on the current
// vehicle and model, one click each or all at once, with a scorecard, each test's own plot and
// a CSV export. The test list, the metrics and the verdicts all come from the core.
import { RUN_COLORS, font } from './ui.js';
import { CHANNEL_MODELS } from './plots.js';

/** What the scorecard shows of each test: [metric key, label, unit, digits]. */
const SHOWN = {
  'iso4138-constant-radius': [
    ['understeer_gradient_deg_per_g', 'Understeer gradient', 'deg/g', 3],
    ['max_lat_acc_mps2', 'Max lateral acceleration', 'm/s²', 2],
    ['characteristic_speed_kmh', 'Characteristic speed', 'km/h', 1],
    ['critical_speed_kmh', 'Critical speed', 'km/h', 1],
  ],
  'iso7401-step': [
    ['yaw_rate_gain_ss_per_s', 'Yaw-rate gain (steady)', '1/s', 3],
    ['yaw_rate_response_time_s', 'Yaw-rate response time', 's', 3],
    ['yaw_rate_peak_response_time_s', 'Yaw-rate peak response time', 's', 3],
    ['yaw_rate_overshoot_pct', 'Yaw-rate overshoot', '%', 1],
    ['lat_acc_response_time_s', 'Lat. acc. response time', 's', 3],
    ['lat_acc_overshoot_pct', 'Lat. acc. overshoot', '%', 1],
  ],
  'iso7401-frequency': [
    ['yaw_rate_gain_1hz_per_s', 'Yaw-rate gain at 1 Hz', '1/s', 3],
    ['yaw_rate_phase_1hz_deg', 'Yaw-rate phase at 1 Hz', 'deg', 1],
    ['yaw_rate_resonance_hz', 'Yaw-rate resonance', 'Hz', 2],
    ['yaw_rate_peak_ratio', 'Gain peak / gain at 0.1 Hz', '', 3],
  ],
  'iso3888-1': [
    ['cones_hit', 'Cones hit', '', 0],
    ['entry_speed_kmh', 'Entry speed', 'km/h', 1],
    ['max_passing_speed_kmh', 'Highest passing speed', 'km/h', 1],
  ],
  'iso3888-2': [
    ['cones_hit', 'Cones hit', '', 0],
    ['entry_speed_kmh', 'Entry speed', 'km/h', 1],
    ['max_passing_speed_kmh', 'Highest passing speed', 'km/h', 1],
  ],
  'sine-with-dwell': [
    ['amplitude_a_deg', 'A (0.3 g)', 'deg', 1],
    ['yaw_rate_ratio_1s_pct', 'Yaw-rate ratio 1.00 s after COS (worst)', '%', 2],
    ['yaw_rate_ratio_175s_pct', 'Yaw-rate ratio 1.75 s after COS (worst)', '%', 2],
    ['lateral_displacement_107s_m', 'Lateral displacement 1.07 s after BOS', 'm', 2],
  ],
};

/** The lane-change speed search's grid: from, to, step (km/h). */
const SEARCH_KMH = [30, 150, 2.5];

export class TestsPanel {
  /** root: the tab's element; bridge: the worker; tests: [{name, label}] from the core;
   * scenario(): the current scenario object; status(text, kind): the page's status line */
  constructor(root, bridge, { tests, scenario, status, workers = () => [bridge] }) {
    this.root = root;
    this.bridge = bridge;
    this.workers = workers;
    this.tests = tests;
    this.scenario = scenario;
    this.status = status;
    this.results = [];
    root.replaceChildren();
    const bar = document.createElement('div');
    bar.className = 'tests-bar';
    this.pick = document.createElement('select');
    this.pick.dataset.testid = 'test-name';
    this.pick.setAttribute('aria-label', 'Standard test');
    for (const t of tests) {
      const o = document.createElement('option');
      o.value = t.name;
      o.textContent = t.label;
      this.pick.append(o);
    }
    this.esc = checkbox('ESC on (the thesis yaw-rate controller, 4DOF)', 'test-esc');
    this.search = checkbox('lane change: search the highest passing speed', 'test-search');
    this.runBtn = button('Run test', 'test-run', true);
    this.allBtn = button('Run all (scorecard)', 'test-run-all');
    this.csvBtn = button('Export CSV', 'test-csv');
    this.csvBtn.disabled = true;
    this.progress = document.createElement('progress');
    this.progress.max = 1;
    this.progress.value = 0;
    this.progress.setAttribute('aria-label', 'Test progress');
    bar.append(this.pick, this.esc.label, this.search.label, this.runBtn, this.allBtn, this.progress, this.csvBtn);
    this.note = document.createElement('p');
    this.note.className = 'note';
    this.note.textContent = 'Each test builds its manoeuvres from the current vehicle and model; the test speed is the scenario’s Speed where the test has one (docs/tests.md has the definitions).';
    this.table = document.createElement('div');
    this.table.className = 'scorecard';
    this.plot = document.createElement('canvas');
    this.plot.className = 'test-plot';
    this.plot.dataset.testid = 'test-plot';
    root.append(this.note, bar, this.table, this.plot);
    this.runBtn.onclick = () => this.runOne(this.pick.value);
    this.allBtn.onclick = () => this.runAll();
    this.csvBtn.onclick = () => this.exportCsv();
  }

  params(name) {
    const p = {};
    if (name === 'sine-with-dwell' && this.esc.box.checked) p.esc = 1;
    return p;
  }

  async request(name, params) {
    const res = await this.bridge.request('handlingTest', { name, scenario: JSON.stringify(this.scenario()), params });
    if (name.startsWith('iso3888') && this.search.box.checked) {
      res.outcome.metrics.max_passing_speed_kmh = await this.searchSpeed(name);
    }
    return res;
  }

  /** The highest entry speed up to which the lane change passes at every speed of the grid
   * (SEARCH_KMH, as `handsim test --param search_to_kmh=150`), the speeds spread over the
   * page's workers. */
  async searchSpeed(name) {
    const [from, to, step] = SEARCH_KMH;
    const speeds = [];
    for (let i = 0; from + i * step <= to + 1e-9; i++) speeds.push(from + i * step);
    const bridges = this.workers();
    const base = this.scenario();
    const verdicts = await Promise.all(
      bridges.map(async (b, w) => {
        const mine = speeds.filter((_, i) => i % bridges.length === w);
        const out = [];
        for (const v of mine) {
          const res = await b.request('handlingTest', { name, scenario: JSON.stringify({ ...base, speed_kmh: v }), params: {} });
          out.push([v, res.outcome.pass === true]);
        }
        return out;
      }),
    );
    const pass = new Map(verdicts.flat());
    let best = null;
    for (const v of speeds) {
      if (!pass.get(v)) break;
      best = v;
    }
    return best;
  }

  async runOne(name) {
    this.status('running');
    this.progress.value = 0;
    const t0 = performance.now();
    try {
      const res = await this.request(name, this.params(name));
      this.progress.value = 1;
      this.results = [{ name, esc: !!this.params(name).esc, outcome: res.outcome, runs: res.runs }];
      this.show(performance.now() - t0);
      this.status('done');
    } catch (e) {
      this.status(e.message, 'error');
    }
  }

  /** Every test, the sine with dwell with the ESC off and (models with per-wheel brakes) on. */
  async runAll() {
    this.status('running');
    const four = (CHANNEL_MODELS.brake_fl_mpa ?? []).includes(this.scenario().model);
    const plan = this.tests.flatMap((t) => (t.name === 'sine-with-dwell' ? [[t.name, { esc: 0 }], ...(four ? [[t.name, { esc: 1 }]] : [])] : [[t.name, this.params(t.name)]]));
    this.results = [];
    const t0 = performance.now();
    try {
      for (let i = 0; i < plan.length; i++) {
        const [name, params] = plan[i];
        const res = await this.request(name, params);
        this.results.push({ name, esc: !!params.esc, outcome: res.outcome, runs: res.runs });
        this.progress.value = (i + 1) / plan.length;
      }
      this.show(performance.now() - t0);
      this.status('done');
    } catch (e) {
      this.status(e.message, 'error');
    }
  }

  show(ms) {
    this.csvBtn.disabled = !this.results.length;
    window.handsim.lastTests = { results: this.results.map((r) => ({ name: r.name, esc: r.esc, outcome: r.outcome })), ms };
    const tbl = document.createElement('table');
    tbl.dataset.testid = 'scorecard';
    const head = document.createElement('tr');
    for (const h of ['Test', 'Verdict', 'Metric', 'Value']) {
      const th = document.createElement('th');
      th.textContent = h;
      head.append(th);
    }
    tbl.append(head);
    for (const r of this.results) {
      const label = (this.tests.find((t) => t.name === r.name)?.label ?? r.name) + (r.name === 'sine-with-dwell' ? (r.esc ? ', ESC on' : ', ESC off') : '');
      const rows = (SHOWN[r.name] ?? []).filter(([k]) => r.outcome.metrics[k] !== undefined);
      rows.forEach(([k, name, unit, digits], i) => {
        const tr = document.createElement('tr');
        tr.dataset.test = r.name;
        tr.dataset.esc = String(r.esc);
        if (i === 0) {
          const t = document.createElement('th');
          t.textContent = label;
          t.rowSpan = rows.length;
          const v = document.createElement('td');
          v.rowSpan = rows.length;
          v.className = r.outcome.pass === true ? 'pass' : r.outcome.pass === false ? 'fail' : '';
          v.textContent = r.outcome.pass === true ? 'pass' : r.outcome.pass === false ? 'fail' : 'no criterion';
          v.title = r.outcome.criteria.filter((c) => !c.pass).map((c) => `${c.name}: ${c.value} ${c.comparison} ${c.limit} fails`).join('\n');
          tr.append(t, v);
        }
        const m = document.createElement('td');
        m.textContent = unit ? `${name} (${unit})` : name;
        const val = document.createElement('td');
        const x = r.outcome.metrics[k];
        val.dataset.key = k;
        val.dataset.value = String(x);
        val.textContent = typeof x === 'number' ? (Math.abs(x) < 1e-3 && x !== 0 ? x.toExponential(1) : x.toFixed(digits)) : '—';
        tr.append(m, val);
        tbl.append(tr);
      });
    }
    const time = document.createElement('p');
    time.className = 'note';
    const runs = this.results.reduce((n, r) => n + r.outcome.runs, 0);
    time.textContent = `${this.results.length} test${this.results.length > 1 ? 's' : ''}, ${runs} runs in ${(ms / 1000).toFixed(2)} s`;
    this.table.replaceChildren(tbl, time);
    const last = this.results[this.results.length - 1];
    if (last) drawTestPlot(this.plot, last);
  }

  exportCsv() {
    const lines = ['test,esc,metric,value'];
    for (const r of this.results) {
      for (const [k, v] of Object.entries(r.outcome.metrics)) if (typeof v !== 'object' || v === null) lines.push([r.name, r.esc, k, v ?? ''].join(','));
      lines.push([r.name, r.esc, 'pass', r.outcome.pass ?? ''].join(','));
      for (const c of r.outcome.criteria) lines.push([r.name, r.esc, `"criterion: ${c.name.replaceAll('"', '""')} ${c.comparison} ${c.limit}"`, c.pass].join(','));
    }
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([lines.join('\n') + '\n'], { type: 'text/csv' }));
    a.download = 'handsim-scorecard.csv';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
}

function checkbox(text, testid) {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.dataset.testid = testid;
  label.append(box, ` ${text}`);
  return { label, box };
}
function button(text, testid, primary = false) {
  const b = document.createElement('button');
  b.textContent = text;
  b.dataset.testid = testid;
  if (primary) b.className = 'primary';
  return b;
}

const col = (run, name) => run.columns[run.names.indexOf(name)] ?? new Float64Array(0);

/** The test's own plot: the handling diagram, the step responses, the Bode plot, the lanes with
 * the cones, or the yaw rates of the sine-with-dwell series. */
function drawTestPlot(canvas, r) {
  const m = r.outcome.metrics;
  const panels = [];
  if (r.name === 'iso4138-constant-radius') {
    const d = m.handling_diagram ?? [];
    panels.push({ title: 'Handling diagram', xLabel: 'lateral acceleration (m/s²)', yLabel: 'deg', series: [
      { label: 'road-wheel steer', x: d.map((q) => q.lat_acc_mps2), y: d.map((q) => q.steer_deg), points: true },
      { label: 'sideslip', x: d.map((q) => q.lat_acc_mps2), y: d.map((q) => q.sideslip_deg), points: true },
    ] });
  } else if (r.name === 'iso7401-step') {
    const run = r.runs[r.runs.length - 1];
    const t = Array.from(col(run, 't_s'));
    const t50 = m.t50_s;
    for (const [ch, label, pre] of [['yaw_rate_degps', 'yaw rate (deg/s)', 'yaw_rate'], ['lat_acc_mps2', 'lateral acceleration (m/s²)', 'lat_acc']]) {
      const marks = [{ x: t50, label: 't0' }, { x: t50 + m[`${pre}_response_time_s`], label: '90 %' }];
      if (m[`${pre}_peak_response_time_s`] != null) marks.push({ x: t50 + m[`${pre}_peak_response_time_s`], label: 'peak' });
      panels.push({ title: `Step steer: ${label}`, xLabel: 'time (s)', yLabel: label, series: [{ label, x: t, y: Array.from(col(run, ch)) }], marks });
    }
  } else if (r.name === 'iso7401-frequency') {
    const b = m.bode ?? [];
    panels.push({ title: 'Bode: yaw-rate gain', xLabel: 'frequency (Hz, log)', yLabel: '1/s', logX: true, series: [{ label: 'gain', x: b.map((q) => q.hz), y: b.map((q) => q.yaw_rate_gain_per_s), points: true }] });
    panels.push({ title: 'Bode: yaw-rate phase', xLabel: 'frequency (Hz, log)', yLabel: 'deg', logX: true, series: [{ label: 'phase', x: b.map((q) => q.hz), y: b.map((q) => q.yaw_rate_phase_deg), points: true }] });
  } else if (r.name.startsWith('iso3888')) {
    const run = r.runs[0];
    const cones = m.cones ?? [];
    const hit = new Set(m.cones_hit_index ?? []);
    panels.push({ title: `Lane change at ${m.entry_speed_kmh} km/h: ${m.cones_hit} cones hit`, xLabel: 'x (m)', yLabel: 'y (m)', series: [
      { label: 'cones', x: cones.filter((_, i) => !hit.has(i)).map((c) => c[0]), y: cones.filter((_, i) => !hit.has(i)).map((c) => c[1]), points: true, color: '#e69f00', noLine: true },
      { label: 'cones hit', x: cones.filter((_, i) => hit.has(i)).map((c) => c[0]), y: cones.filter((_, i) => hit.has(i)).map((c) => c[1]), points: true, color: '#d62728', noLine: true },
      { label: 'centre of gravity', x: Array.from(col(run, 'x_m')), y: Array.from(col(run, 'y_m')), color: '#0072b2' },
    ] });
  } else if (r.name === 'sine-with-dwell') {
    const bos = 0.5;
    const cos = bos + 1 / 0.7 + 0.5;
    panels.push({ title: `Sine with dwell, ESC ${r.esc ? 'on' : 'off'}: yaw rate per amplitude`, xLabel: 'time (s)', yLabel: 'yaw rate (deg/s)',
      series: r.runs.slice(1).map((run, i) => ({ label: run.label, x: Array.from(col(run, 't_s')), y: Array.from(col(run, 'yaw_rate_degps')), color: RUN_COLORS[i % RUN_COLORS.length] })),
      marks: [{ x: cos, label: 'COS' }, { x: cos + 1, label: '+1.00 s' }, { x: cos + 1.75, label: '+1.75 s' }] });
  }
  drawPanels(canvas, panels);
}

// A small X–Y chart: uPlot draws against one shared x axis, these are parametric curves,
// scattered points and a log-frequency axis
function drawPanels(canvas, panels) {
  const W = Math.max(320, canvas.parentElement.getBoundingClientRect().width - 8);
  const PH = 230;
  const H = PH * Math.max(1, panels.length);
  const dpr = window.devicePixelRatio || 1;
  canvas.width = W * dpr;
  canvas.height = H * dpr;
  canvas.style.width = `${W}px`;
  canvas.style.height = `${H}px`;
  const c = canvas.getContext('2d');
  c.setTransform(dpr, 0, 0, dpr, 0, 0);
  c.clearRect(0, 0, W, H);
  panels.forEach((p, k) => drawPanel(c, p, 0, k * PH, W, PH));
}

function drawPanel(c, p, ox, oy, W, H) {
  const L = 58, R = 12, T = 24, B = 34;
  const tx = (v) => (p.logX ? Math.log10(v) : v);
  let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
  for (const s of p.series)
    for (let i = 0; i < s.x.length; i++) {
      if (!Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
      x0 = Math.min(x0, tx(s.x[i]));
      x1 = Math.max(x1, tx(s.x[i]));
      y0 = Math.min(y0, s.y[i]);
      y1 = Math.max(y1, s.y[i]);
    }
  c.fillStyle = '#212529';
  c.font = font(12, '600');
  c.fillText(p.title, ox + L, oy + 15);
  if (!Number.isFinite(x0)) return;
  if (x1 - x0 < 1e-12) [x0, x1] = [x0 - 1, x1 + 1];
  const pad = (y1 - y0) * 0.08 || 1;
  [y0, y1] = [y0 - pad, y1 + pad];
  const px = (v) => ox + L + ((tx(v) - x0) / (x1 - x0)) * (W - L - R);
  const py = (v) => oy + H - B - ((v - y0) / (y1 - y0)) * (H - B - T);
  c.strokeStyle = '#adb5bd';
  c.lineWidth = 1;
  c.strokeRect(ox + L, oy + T, W - L - R, H - B - T);
  c.fillStyle = '#495057';
  c.font = font(11);
  const ticks = (a, b) => [a, (a + b) / 2, b];
  for (const v of ticks(y0, y1)) {
    const t = short(v);
    c.fillText(t, ox + L - 6 - c.measureText(t).width, py(v) + 4);
  }
  for (const u of ticks(x0, x1)) {
    const v = p.logX ? 10 ** u : u;
    const t = short(v);
    c.fillText(t, px(v) - c.measureText(t).width / 2, oy + H - B + 14);
  }
  c.fillText(p.xLabel, ox + L, oy + H - 4);
  c.save();
  c.translate(ox + 12, oy + H / 2 + 30);
  c.rotate(-Math.PI / 2);
  c.fillText(p.yLabel, 0, 0);
  c.restore();
  p.series.forEach((s, i) => {
    const color = s.color ?? RUN_COLORS[i % RUN_COLORS.length];
    c.strokeStyle = color;
    c.fillStyle = color;
    c.lineWidth = 1.5;
    if (!s.noLine) {
      c.beginPath();
      s.x.forEach((x, j) => (j ? c.lineTo(px(x), py(s.y[j])) : c.moveTo(px(x), py(s.y[j]))));
      c.stroke();
    }
    if (s.points) for (let j = 0; j < s.x.length; j++) c.fillRect(px(s.x[j]) - 2.5, py(s.y[j]) - 2.5, 5, 5);
  });
  for (const mk of p.marks ?? []) {
    c.strokeStyle = '#495057';
    c.setLineDash([4, 3]);
    c.beginPath();
    c.moveTo(px(mk.x), oy + T);
    c.lineTo(px(mk.x), oy + H - B);
    c.stroke();
    c.setLineDash([]);
    c.fillStyle = '#495057';
    c.fillText(mk.label, px(mk.x) + 3, oy + T + 12);
  }
  // the legend, right-aligned along the top
  let lx = ox + W - R;
  for (let i = p.series.length - 1; i >= 0; i--) {
    const s = p.series[i];
    if (!s.label || p.series.length > 6) continue;
    const w = c.measureText(s.label).width;
    lx -= w + 22;
    c.fillStyle = s.color ?? RUN_COLORS[i % RUN_COLORS.length];
    c.fillRect(lx, oy + 8, 12, 4);
    c.fillStyle = '#212529';
    c.fillText(s.label, lx + 15, oy + 13);
  }
}

function short(v) {
  const a = Math.abs(v);
  return a >= 100 ? v.toFixed(0) : a >= 1 ? v.toFixed(1) : v.toPrecision(2);
}
