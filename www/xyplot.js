// An X-Y plot of one channel against another for every run (the handling characteristic:
// road-wheel steer against lateral acceleration). uPlot plots against time; this small canvas
// plot draws parametric curves, which uPlot's time-ordered x axis does not.
// The curves are drawn once per set of runs; following the playback (a dot per run at the
// current time) redraws only the dots, on a transparent canvas laid over the curves.
import { CHANNELS } from './plots.js';

const L = 56; // left margin (y labels)
const B = 30; // bottom margin (x labels)

export class XYPlot {
  /** cell: element to fill; state: {x, y} channel names (kept by the caller across rebuilds) */
  constructor(cell, state) {
    this.cell = cell;
    this.state = state;
    this.runs = [];
    this.time = 0;
    this.namesKey = null;
    cell.replaceChildren();
    const head = document.createElement('div');
    head.className = 'plot-head';
    const lab = document.createElement('span');
    lab.textContent = 'X–Y:';
    this.selY = this.select('y', 'X-Y plot, vertical channel');
    this.selX = this.select('x', 'X-Y plot, horizontal channel');
    head.append(lab, this.selY, document.createTextNode(' vs '), this.selX);
    this.canvas = document.createElement('canvas');
    this.canvas.dataset.testid = 'xy-plot';
    this.overlay = document.createElement('canvas');
    this.overlay.className = 'xy-overlay';
    this.overlay.dataset.testid = 'xy-dots';
    const stack = document.createElement('div');
    stack.className = 'xy-stack';
    stack.append(this.canvas, this.overlay);
    cell.append(head, stack);
    this.dots = [];
  }

  select(key, label) {
    const s = document.createElement('select');
    s.setAttribute('aria-label', label);
    s.onchange = () => {
      this.state[key] = s.value;
      this.draw();
    };
    return s;
  }

  setRuns(runs) {
    this.runs = runs;
    const names = new Set();
    for (const r of runs) for (const n of r.names) if (n !== 't_s') names.add(n);
    const list = names.size ? [...names] : Object.keys(CHANNELS);
    const key = list.join(',');
    if (key !== this.namesKey) {
      this.namesKey = key;
      for (const [sel, k] of [[this.selY, 'y'], [this.selX, 'x']]) {
        sel.replaceChildren(
          ...list.map((n) => {
            const o = document.createElement('option');
            o.value = n;
            o.textContent = CHANNELS[n] ?? n;
            return o;
          }),
        );
        sel.value = this.state[k];
      }
    }
    this.draw();
  }

  resize() {
    this.size = null;
    this.draw();
  }

  /** Draws the curves (into the offscreen image), then the playback dots. */
  draw() {
    if (!this.size) {
      const r = this.cell.getBoundingClientRect();
      this.size = { W: Math.max(200, r.width - 6), H: Math.max(120, r.height - 34) };
    }
    const { W, H } = this.size;
    const dpr = window.devicePixelRatio || 1;
    for (const cv of [this.canvas, this.overlay]) {
      cv.width = W * dpr;
      cv.height = H * dpr;
      cv.style.width = `${W}px`;
      cv.style.height = `${H}px`;
    }
    this.dots = [];
    const c = this.canvas.getContext('2d');
    c.scale(dpr, dpr);
    const { x: cx, y: cy } = this.state;
    this.series = this.runs
      .filter((q) => q.index.has(cx) && q.index.has(cy))
      .map((q) => ({ x: q.col(cx), y: q.col(cy), t: q.col('t_s'), color: q.color, dash: q.dash }));
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const s of this.series)
      for (let i = 0; i < s.x.length; i++) {
        if (!Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
        x0 = Math.min(x0, s.x[i]);
        x1 = Math.max(x1, s.x[i]);
        y0 = Math.min(y0, s.y[i]);
        y1 = Math.max(y1, s.y[i]);
      }
    this.map = null;
    if (Number.isFinite(x0)) {
      if (x1 - x0 < 1e-12) [x0, x1] = [x0 - 1, x1 + 1];
      if (y1 - y0 < 1e-12) [y0, y1] = [y0 - 1, y1 + 1];
      const px = (v) => L + ((v - x0) / (x1 - x0)) * (W - L - 8);
      const py = (v) => H - B - ((v - y0) / (y1 - y0)) * (H - B - 8);
      this.map = { px, py };
      c.strokeStyle = '#adb5bd';
      c.strokeRect(L, 8, W - L - 8, H - B - 8);
      c.fillStyle = '#495057';
      c.font = '11px system-ui, sans-serif';
      c.fillText(fmt(x0), L, H - B + 13);
      const hx = fmt(x1);
      c.fillText(hx, W - 8 - c.measureText(hx).width, H - B + 13);
      c.fillText(fmt(y1), 2, 16);
      c.fillText(fmt(y0), 2, H - B);
      c.fillText(CHANNELS[cx] ?? cx, L + 4, H - 4);
      c.save();
      c.translate(12, H / 2 + 40);
      c.rotate(-Math.PI / 2);
      c.fillText(CHANNELS[cy] ?? cy, 0, 0);
      c.restore();
      for (const s of this.series) {
        c.strokeStyle = s.color;
        c.setLineDash(s.dash ?? []);
        c.lineWidth = 1.5;
        c.beginPath();
        for (let i = 0; i < s.x.length; i++) {
          const X = px(s.x[i]);
          const Y = py(s.y[i]);
          i ? c.lineTo(X, Y) : c.moveTo(X, Y);
        }
        c.stroke();
      }
      c.setLineDash([]);
    }
    this.setTime(this.time);
  }

  /** A dot on every run's curve at time t (the animation and the plot cursors). */
  setTime(t) {
    this.time = t;
    if (!this.size) return;
    const dpr = window.devicePixelRatio || 1;
    const c = this.overlay.getContext('2d');
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    // clear only where the last dots were
    for (const [X, Y] of this.dots) c.clearRect(X - 7, Y - 7, 14, 14);
    this.dots = [];
    if (!this.map || !Number.isFinite(t)) return;
    for (const s of this.series) {
      const n = s.t.length;
      if (!n) continue;
      const dt = n > 1 ? s.t[1] - s.t[0] : 1;
      const i = Math.max(0, Math.min(n - 1, Math.round((t - s.t[0]) / dt)));
      if (!Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
      c.fillStyle = s.color;
      c.strokeStyle = '#fff';
      c.lineWidth = 1.5;
      const [X, Y] = [this.map.px(s.x[i]), this.map.py(s.y[i])];
      this.dots.push([X, Y]);
      c.beginPath();
      c.arc(X, Y, 4.5, 0, 2 * Math.PI);
      c.fill();
      c.stroke();
    }
  }
}

function fmt(v) {
  return Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3);
}
