// Time plots with uPlot: columns in, synced cursors, one series per run.
import uPlot from '../vendor/uPlot.esm.js';
import { XYPlot } from './xyplot.js';

import { RUN_COLORS, RUN_DASHES, UI, font } from './ui.js';
export { RUN_COLORS };

// label and unit of each channel, from the core's channel table (`setChannelTable` at boot)
export const CHANNELS = {};
// the models that have each channel
export const CHANNEL_MODELS = {};
export function setChannelTable(list) {
  for (const c of list) {
    CHANNELS[c.name] = c.unit && c.unit !== '-' ? `${c.label} (${c.unit})` : c.label;
    CHANNEL_MODELS[c.name] = c.models;
  }
}
export const DEFAULT_PLOTS = ['yaw_rate_degps', 'lat_acc_mps2', 'swa_deg', 'sideslip_deg'];

/** A value as a person reads it: 4 significant digits, no exponent for everyday sizes. */
function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential(3) : String(Number(v.toPrecision(4)));
}

/** An axis with the projector scale's fonts and a grid that reads on a projector. */
function axis(label, size) {
  const grid = { stroke: UI.projector ? '#adb5bd' : '#e9ecef', width: UI.scale };
  return { label, size: size * UI.scale, font: font(11), labelFont: font(12, 'bold'), grid, ticks: grid, stroke: UI.projector ? '#000' : '#495057' };
}

/** The window of a brake plot's mean, s. */
const MEAN_WINDOW_S = 0.1;

/** The mean of `y` over the `w` seconds ending at each sample (a running sum). */
function movingMean(t, y, w) {
  const out = new Float64Array(y.length);
  let sum = 0;
  let j = 0;
  for (let i = 0; i < y.length; i++) {
    sum += y[i];
    while (t[i] - t[j] > w - 1e-9 && j < i) sum -= y[j++];
    out[i] = sum / (i - j + 1);
  }
  return out;
}

/** What the plots can be drawn against: the channel and the axis label. */
export const X_AXES = {
  t_s: 'time (s)',
  distance_travelled_m: 'distance travelled (m)',
};

/** y at x by linear interpolation in a non-decreasing xs (clamped at its ends). */
function interpAt(xs, ys, x) {
  const n = xs.length;
  if (!n) return NaN;
  if (x <= xs[0]) return ys[0];
  if (x >= xs[n - 1]) return ys[n - 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid;
    else hi = mid;
  }
  const dx = xs[hi] - xs[lo];
  return dx > 0 ? ys[lo] + ((ys[hi] - ys[lo]) * (x - xs[lo])) / dx : ys[hi];
}

/** Column y over the run's own xs, resampled at grid (null beyond the run's last x). */
function resample(xs, ys, grid) {
  const out = new Array(grid.length);
  const last = xs[xs.length - 1];
  let j = 0;
  for (let i = 0; i < grid.length; i++) {
    const g = grid[i];
    if (!(g <= last)) {
      out[i] = null;
      continue;
    }
    while (j < xs.length - 2 && xs[j + 1] <= g) j++;
    const dx = xs[j + 1] - xs[j];
    out[i] = dx > 0 && g > xs[j] ? ys[j] + ((ys[j + 1] - ys[j]) * (g - xs[j])) / dx : ys[j];
  }
  return out;
}

// plotted channel -> the channel of what the driver aims at, drawn with it
const AIMS = {
  yaw_rate_degps: { channel: 'yaw_rate_ref_degps', label: 'reference' },
  speed_kmh: { channel: 'speed_plan_kmh', label: 'planned' },
};

export class PlotPanel {
  /** container: element; onScrub(t) when the user moves the cursor over a plot */
  constructor(container, { onScrub }) {
    this.container = container;
    this.onScrub = onScrub;
    this.sync = uPlot.sync('handsim');
    this.choices = [...DEFAULT_PLOTS];
    this.plots = [];
    this.runs = [];
    this.programmatic = false;
    this.xy = { x: 'lat_acc_mps2', y: 'steer_deg' }; // the handling characteristic
    this.means = new Set(); // the channels drawn as their mean over MEAN_WINDOW_S
    this.xKey = 't_s'; // a key of X_AXES
  }

  /** The run whose x column is the plots' x axis: the one that goes furthest along it. */
  xRun(runs) {
    const end = (r) => {
      const c = r.col(this.xKey);
      return c.length ? c[c.length - 1] : -Infinity;
    };
    return runs.reduce((a, r) => (!a || end(r) > end(a) ? r : a), null);
  }

  /** The x value at time t on the axis run (t itself on a time axis). */
  xAt(t) {
    const r = this.axisRun;
    return this.xKey === 't_s' || !r ? t : interpAt(r.col('t_s'), r.col(this.xKey), t);
  }

  /** The time at x on the axis run. */
  tAt(x) {
    const r = this.axisRun;
    return this.xKey === 't_s' || !r ? x : interpAt(r.col(this.xKey), r.col('t_s'), x);
  }

  setRuns(runs) {
    this.runs = runs;
    // same channels on offer and plots in place: new data into the existing plots (a new run
    // after a drag is drawn without rebuilding the panel)
    const key = this.available().join(',');
    if (this.plots.length && key === this.availKey) this.update();
    else this.render();
  }

  /** Data and series of plot `ch` for the current runs, on the axis run's x column. */
  plotData(ch) {
    // uPlot needs one x array: against time, shorter runs are padded with nulls; against
    // distance, every run is resampled at the axis run's distances
    const runs = this.runs.filter((r) => r.names.includes(ch) && r.names.includes(this.xKey));
    const axisRun = this.xRun(runs);
    this.axisRun = axisRun ?? this.axisRun;
    const x = axisRun ? axisRun.col(this.xKey) : new Float64Array(0);
    const data = [x];
    const series = [];
    const padded = (r, y) => {
      if (this.xKey !== 't_s') return r === axisRun ? y : resample(r.col(this.xKey), y, x);
      if (y.length >= x.length) return y;
      const col = new Array(x.length);
      for (let i = 0; i < x.length; i++) col[i] = i < y.length ? y[i] : null;
      return col;
    };
    const mean = this.means.has(ch);
    for (const r of runs) {
      data.push(padded(r, mean ? movingMean(r.col('t_s'), r.col(ch), MEAN_WINDOW_S) : r.col(ch)));
      series.push({ label: mean ? `${r.label} (${MEAN_WINDOW_S} s mean)` : r.label, stroke: r.color, dash: r.dash, width: UI.scale * (r === this.runs[this.runs.length - 1] ? 2 : 1.25) });
    }
    // a plot also shows what the driver aims at, thin and grey, from the latest run: the
    // reference yaw rate with yaw control, the planned speed with a speed plan
    const latest = runs[runs.length - 1];
    const aim = AIMS[ch];
    if (aim && latest?.names.includes(aim.channel)) {
      data.push(padded(latest, latest.col(aim.channel)));
      series.push({ label: `${aim.label} (run ${latest.n})`, stroke: '#495057', dash: [4, 3], width: UI.scale });
    }
    return { data, series };
  }

  /** The brake pressure limit of the latest run's car, for a brake pressure plot (else null). */
  brakeMax(ch) {
    if (!/^brake_(fl|fr|rl|rr)_mpa$/.test(ch)) return null;
    const r = this.runs[this.runs.length - 1];
    return r?.scenario?.vehicle?.max_brake_pressure_mpa ?? this.defaultMaxBrake;
  }

  update() {
    this.plots.forEach((u, k) => {
      const { data, series } = this.plotData(this.choices[k]);
      u.batch(() => {
        for (let i = u.series.length - 1; i >= 1; i--) u.delSeries(i);
        for (const s of series) u.addSeries(s);
        u.setData(data);
      });
    });
    this.xyPlot.setRuns(this.runs);
  }

  available() {
    const names = new Set();
    for (const r of this.runs) for (const n of r.names) if (n !== 't_s') names.add(n);
    return [...names];
  }

  render() {
    this.container.replaceChildren();
    this.plots.forEach((p) => p.destroy());
    this.plots = [];
    const avail = this.available();
    this.availKey = avail.join(',');
    this.choices.forEach((ch, k) => {
      const cell = document.createElement('div');
      cell.className = 'plot-cell';
      const sel = document.createElement('select');
      sel.setAttribute('aria-label', `Channel of plot ${k + 1}`);
      sel.dataset.testid = `plot-channel-${k}`;
      for (const n of avail.length ? avail : Object.keys(CHANNELS)) {
        const o = document.createElement('option');
        o.value = n;
        o.textContent = CHANNELS[n] ?? n;
        sel.append(o);
      }
      if (!avail.includes(ch) && avail.length) this.choices[k] = ch = avail.includes(DEFAULT_PLOTS[k]) ? DEFAULT_PLOTS[k] : avail[0];
      sel.value = ch;
      sel.onchange = () => {
        this.choices[k] = sel.value;
        this.render();
      };
      const png = document.createElement('button');
      png.textContent = 'PNG';
      png.title = 'Download this plot as PNG';
      png.className = 'small';
      png.onclick = () => this.exportPng(k);
      const head = document.createElement('div');
      head.className = 'plot-head';
      head.append(sel, png);
      if (this.brakeMax(ch)) {
        // a controller that switches the pressure at every sample draws as a solid block: its
        // mean over a short window shows the level
        const lab = document.createElement('label');
        lab.className = 'plot-mean';
        const box = document.createElement('input');
        box.type = 'checkbox';
        box.dataset.testid = `plot-mean-${k}`;
        box.checked = this.means.has(ch);
        box.onchange = () => {
          if (box.checked) this.means.add(ch);
          else this.means.delete(ch);
          this.render();
        };
        lab.append(box, ` ${MEAN_WINDOW_S} s mean`);
        lab.title = `Draw the pressure averaged over ${MEAN_WINDOW_S} s (the controller switches it at every sample)`;
        head.append(lab);
      }
      // the values at the cursor, one per run (the hover readout)
      const readout = document.createElement('div');
      readout.className = 'plot-readout';
      readout.setAttribute('aria-live', 'off');
      const holder = document.createElement('div');
      holder.className = 'plot-holder';
      holder.readout = readout;
      cell.append(head, readout, holder);
      this.container.append(cell);
      this.plots.push(this.makePlot(holder, ch));
      // the plot's text alternative
      holder.setAttribute('role', 'img');
      holder.setAttribute('aria-label', `${CHANNELS[ch] ?? ch} against ${X_AXES[this.xKey].replace(/ \(.*\)$/, '')}, ${this.runs.length} run${this.runs.length === 1 ? '' : 's'}`);
    });
    const xy = document.createElement('div');
    xy.className = 'plot-cell xy';
    this.container.append(xy);
    this.xyPlot = new XYPlot(xy, this.xy);
    this.xyPlot.setRuns(this.runs);
    this.xyPlot.setTime(this.time);
  }

  makePlot(holder, ch) {
    const { data, series: ys } = this.plotData(ch);
    const series = [{ label: X_AXES[this.xKey] }, ...ys];
    const rect = holder.getBoundingClientRect();
    const opts = {
      width: Math.max(200, rect.width || 320),
      height: Math.max(120, (rect.height || 200) - 4),
      series,
      legend: { show: false },
      cursor: { y: false, sync: { key: this.sync.key }, drag: { x: true, y: false } },
      scales: { x: { time: false }, y: this.brakeMax(ch) ? { range: [0, 1.05 * this.brakeMax(ch)] } : {} },
      axes: [axis(X_AXES[this.xKey], 36), axis(CHANNELS[ch] ?? ch, 56)],
      hooks: {
        // a brake pressure plot marks the pressure limit (the controller's "fraction of the maximum")
        draw: [
          (u) => {
            const max = this.brakeMax(ch);
            if (!max) return;
            const y = u.valToPos(max, 'y', true);
            const c = u.ctx;
            c.save();
            c.strokeStyle = '#c92a2a';
            c.setLineDash([6, 4]);
            c.lineWidth = UI.scale * devicePixelRatio;
            c.beginPath();
            c.moveTo(u.bbox.left, y);
            c.lineTo(u.bbox.left + u.bbox.width, y);
            c.stroke();
            c.fillStyle = '#c92a2a';
            c.font = font(11 * devicePixelRatio);
            const label = `maximum ${max} MPa`;
            c.fillText(label, u.bbox.left + u.bbox.width - c.measureText(label).width - 6, y + 14 * UI.scale * devicePixelRatio);
            c.restore();
          },
        ],
        setCursor: [
          (u) => {
            const i = u.cursor.idx;
            if (i != null && holder.readout) {
              const vals = u.series.slice(1).map((sr, k) => {
                const v = u.data[k + 1][i];
                return v == null ? '' : `<span style="color:${sr._stroke ?? sr.stroke}">${sr.label.split(':')[0]}: ${fmt(v)}</span>`;
              });
              const xName = this.xKey === 't_s' ? 't' : 'distance';
              const xUnit = this.xKey === 't_s' ? 's' : 'm';
              holder.readout.innerHTML = `${xName} ${fmt(u.data[0][i])} ${xUnit} · ${vals.filter(Boolean).join(' · ')}`;
            }
            if (this.programmatic || i == null || u.cursor.left < 0) return;
            const tt = this.tAt(u.posToVal(u.cursor.left, 'x'));
            if (Number.isFinite(tt)) this.onScrub(tt);
          },
        ],
      },
    };
    const u = new uPlot(opts, data, holder);
    this.sync.sub(u);
    return u;
  }

  /** Moves every plot's cursor to time t (from the animation). */
  setTime(t) {
    this.time = t;
    this.xyPlot?.setTime(t);
    this.programmatic = true;
    try {
      for (const u of this.plots) {
        if (!u.data[0].length) continue;
        const left = u.valToPos(this.xAt(t), 'x');
        u.setCursor({ left, top: 10 }, false);
      }
    } finally {
      this.programmatic = false;
    }
  }

  resize() {
    this.xyPlot?.resize();
    this.plots.forEach((u) => {
      const r = u.root.parentElement.getBoundingClientRect();
      u.setSize({ width: Math.max(200, r.width), height: Math.max(120, r.height - 4) });
    });
  }

  exportPng(k) {
    const u = this.plots[k];
    if (!u) return;
    const a = document.createElement('a');
    a.href = u.ctx.canvas.toDataURL('image/png');
    a.download = `handsim-${this.choices[k]}.png`;
    a.click();
  }
}
