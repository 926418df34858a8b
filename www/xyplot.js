// An X-Y plot of one channel against another for every run (the handling characteristic:
// road-wheel steer against lateral acceleration). uPlot plots against time; this small canvas
// plot draws parametric curves, which uPlot's time-ordered x axis does not.
import { CHANNELS } from './plots.js';

export function renderXY(cell, runs, state, onChange) {
  cell.replaceChildren();
  const head = document.createElement('div');
  head.className = 'plot-head';
  const mk = (key, label) => {
    const s = document.createElement('select');
    s.setAttribute('aria-label', label);
    const names = new Set();
    for (const r of runs) for (const n of r.names) if (n !== 't_s') names.add(n);
    for (const n of names.size ? names : Object.keys(CHANNELS)) {
      const o = document.createElement('option');
      o.value = n;
      o.textContent = CHANNELS[n] ?? n;
      s.append(o);
    }
    s.value = state[key];
    s.onchange = () => {
      state[key] = s.value;
      onChange();
    };
    return s;
  };
  const lab = document.createElement('span');
  lab.textContent = 'X–Y:';
  head.append(lab, mk('y', 'X-Y plot, vertical channel'), document.createTextNode(' vs '), mk('x', 'X-Y plot, horizontal channel'));
  const cv = document.createElement('canvas');
  cv.dataset.testid = 'xy-plot';
  cell.append(head, cv);
  const r = cell.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  const W = Math.max(200, r.width - 6);
  const H = Math.max(120, r.height - 34);
  cv.width = W * dpr;
  cv.height = H * dpr;
  cv.style.width = `${W}px`;
  cv.style.height = `${H}px`;
  const c = cv.getContext('2d');
  c.scale(dpr, dpr);
  const series = runs.filter((q) => q.index.has(state.x) && q.index.has(state.y)).map((q) => ({ x: q.col(state.x), y: q.col(state.y), color: q.color }));
  let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
  for (const s of series)
    for (let i = 0; i < s.x.length; i++) {
      if (!Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
      x0 = Math.min(x0, s.x[i]);
      x1 = Math.max(x1, s.x[i]);
      y0 = Math.min(y0, s.y[i]);
      y1 = Math.max(y1, s.y[i]);
    }
  if (!Number.isFinite(x0)) return;
  if (x1 - x0 < 1e-12) [x0, x1] = [x0 - 1, x1 + 1];
  if (y1 - y0 < 1e-12) [y0, y1] = [y0 - 1, y1 + 1];
  const L = 56;
  const B = 30;
  const px = (v) => L + ((v - x0) / (x1 - x0)) * (W - L - 8);
  const py = (v) => H - B - ((v - y0) / (y1 - y0)) * (H - B - 8);
  c.strokeStyle = '#adb5bd';
  c.strokeRect(L, 8, W - L - 8, H - B - 8);
  c.fillStyle = '#495057';
  c.font = '11px system-ui, sans-serif';
  c.fillText(fmt(x0), L, H - B + 13);
  const hx = fmt(x1);
  c.fillText(hx, W - 8 - c.measureText(hx).width, H - B + 13);
  c.fillText(fmt(y1), 2, 16);
  c.fillText(fmt(y0), 2, H - B);
  c.fillText(CHANNELS[state.x] ?? state.x, L + 4, H - 4);
  c.save();
  c.translate(12, H / 2 + 40);
  c.rotate(-Math.PI / 2);
  c.fillText(CHANNELS[state.y] ?? state.y, 0, 0);
  c.restore();
  for (const s of series) {
    c.strokeStyle = s.color;
    c.lineWidth = 1.5;
    c.beginPath();
    for (let i = 0; i < s.x.length; i++) {
      const X = px(s.x[i]);
      const Y = py(s.y[i]);
      i ? c.lineTo(X, Y) : c.moveTo(X, Y);
    }
    c.stroke();
  }
}

function fmt(v) {
  return Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3);
}
