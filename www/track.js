// The track: a canvas in metres (grid, scale bar, zoom with the wheel, pan by dragging empty
// space) with the target points (click empty space to add at the end, drag to move,
// Shift+click a segment to insert, right-click or Delete to remove), the driven paths of every
// run, the misses of the latest run, and the car at the animation time drawn to scale.
import { UI, font } from './ui.js';

export class Track {
  constructor(canvas, { onPointsChanged, onPointsDragging }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    // the car on a transparent canvas over the track: an animation frame redraws the car only
    // (a run's path is thousands of segments; the car moves 60 times a second)
    this.carCanvas = document.createElement('canvas');
    this.carCanvas.className = 'track-car';
    this.carCanvas.setAttribute('aria-hidden', 'true');
    canvas.after(this.carCanvas);
    this.carCtx = this.carCanvas.getContext('2d');
    this.carBox = null;
    this.onPointsChanged = onPointsChanged;
    this.onPointsDragging = onPointsDragging ?? (() => {});
    this.points = null; // [[x,y],...] or null for open-loop scenarios
    this.runs = [];
    this.vehicle = null;
    this.time = 0;
    this.view = { scale: 3, ox: 40, oy: 300 }; // screen = (ox + x*scale, oy - y*scale)
    this.selected = -1;
    this.drag = null;
    this.hitRadiusM = 1;
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.setAttribute('aria-label', 'Track editor: click to add a target, drag to move, Delete to remove, arrow keys move the selected target, wheel to zoom');
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => this.context(e));
    canvas.addEventListener('keydown', (e) => this.key(e));
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(100, r.width) * dpr;
    this.canvas.height = Math.max(100, r.height) * dpr;
    this.canvas.style.width = `${Math.max(100, r.width)}px`;
    this.canvas.style.height = `${Math.max(100, r.height)}px`;
    this.carCanvas.width = this.canvas.width;
    this.carCanvas.height = this.canvas.height;
    this.carCanvas.style.width = this.canvas.style.width;
    this.carCanvas.style.height = this.canvas.style.height;
    this.carBox = null;
    this.dpr = dpr;
    this.draw();
  }

  get w() {
    return this.canvas.width / this.dpr;
  }
  get h() {
    return this.canvas.height / this.dpr;
  }
  toScreen([x, y]) {
    return [this.view.ox + x * this.view.scale, this.view.oy - y * this.view.scale];
  }
  toWorld(sx, sy) {
    return [(sx - this.view.ox) / this.view.scale, (this.view.oy - sy) / this.view.scale];
  }

  setScenario(points, vehicle, hitRadiusM = 1) {
    this.points = points ? points.map((p) => [...p]) : null;
    this.vehicle = vehicle;
    this.hitRadiusM = hitRadiusM;
    this.draw();
  }
  setRuns(runs) {
    this.runs = runs;
    this.draw();
  }
  setTime(t) {
    this.time = t;
    this.paint();
  }

  /** Fits the points and all runs into view. */
  resetView() {
    const xs = [];
    const ys = [];
    for (const p of this.points ?? []) {
      xs.push(p[0]);
      ys.push(p[1]);
    }
    for (const r of this.runs) {
      const x = r.col('x_m');
      const y = r.col('y_m');
      for (let i = 0; i < x.length; i += 10) {
        xs.push(x[i]);
        ys.push(y[i]);
      }
    }
    if (!xs.length) {
      xs.push(0, 50);
      ys.push(-20, 20);
    }
    const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
    const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
    const pad = 30;
    const scale = Math.min((this.w - 2 * pad) / Math.max(1, x1 - x0), (this.h - 2 * pad) / Math.max(1, y1 - y0));
    this.view.scale = Math.max(0.05, Math.min(200, scale));
    this.view.ox = pad + (this.w - 2 * pad - (x1 - x0) * this.view.scale) / 2 - x0 * this.view.scale;
    this.view.oy = this.h - pad - (this.h - 2 * pad - (y1 - y0) * this.view.scale) / 2 + y0 * this.view.scale;
    this.draw();
  }

  pointAt(sx, sy) {
    if (!this.points) return -1;
    let best = -1;
    let bd = 10;
    this.points.forEach((p, i) => {
      const [px, py] = this.toScreen(p);
      const d = Math.hypot(px - sx, py - sy);
      if (d < bd) {
        bd = d;
        best = i;
      }
    });
    return best;
  }

  segmentAt(sx, sy) {
    if (!this.points) return -1;
    let best = -1;
    let bd = 8;
    for (let i = 0; i + 1 < this.points.length; i++) {
      const [ax, ay] = this.toScreen(this.points[i]);
      const [bx, by] = this.toScreen(this.points[i + 1]);
      const dx = bx - ax;
      const dy = by - ay;
      const l2 = dx * dx + dy * dy || 1;
      const t = Math.max(0, Math.min(1, ((sx - ax) * dx + (sy - ay) * dy) / l2));
      const d = Math.hypot(sx - ax - t * dx, sy - ay - t * dy);
      if (d < bd) {
        bd = d;
        best = i;
      }
    }
    return best;
  }

  local(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  down(e) {
    if (e.button !== 0) return;
    this.canvas.focus();
    const [sx, sy] = this.local(e);
    const i = this.pointAt(sx, sy);
    this.canvas.setPointerCapture(e.pointerId);
    if (i >= 0) {
      this.selected = i;
      this.drag = { kind: 'point', i, moved: false };
    } else {
      this.drag = { kind: 'pan', sx, sy, ox: this.view.ox, oy: this.view.oy, moved: false, shift: e.shiftKey };
    }
    this.draw();
  }

  move(e) {
    const [sx, sy] = this.local(e);
    this.canvas.style.cursor = this.pointAt(sx, sy) >= 0 ? 'grab' : 'crosshair';
    if (!this.drag) return;
    if (this.drag.kind === 'point') {
      const [x, y] = this.toWorld(sx, sy);
      this.points[this.drag.i] = [round1(x), round1(y)];
      this.drag.moved = true;
      this.onPointsDragging(this.points);
    } else {
      const dx = sx - this.drag.sx;
      const dy = sy - this.drag.sy;
      if (Math.hypot(dx, dy) > 3) this.drag.moved = true;
      this.view.ox = this.drag.ox + dx;
      this.view.oy = this.drag.oy + dy;
    }
    this.draw();
  }

  up(e) {
    const d = this.drag;
    this.drag = null;
    if (!d) return;
    const [sx, sy] = this.local(e);
    if (d.kind === 'point' && d.moved) this.changed();
    else if (d.kind === 'pan' && !d.moved && this.points) {
      const [x, y] = this.toWorld(sx, sy).map(round1);
      const seg = d.shift ? this.segmentAt(sx, sy) : -1;
      if (seg >= 0) {
        this.points.splice(seg + 1, 0, [x, y]);
        this.selected = seg + 1;
      } else {
        this.points.push([x, y]);
        this.selected = this.points.length - 1;
      }
      this.changed();
    }
    this.draw();
  }

  context(e) {
    e.preventDefault();
    const [sx, sy] = this.local(e);
    const i = this.pointAt(sx, sy);
    if (i > 0) this.remove(i);
  }

  remove(i) {
    if (!this.points || i <= 0 || this.points.length <= 2) return; // keep the start and one target
    this.points.splice(i, 1);
    this.selected = Math.min(i, this.points.length - 1);
    this.changed();
  }

  key(e) {
    if (!this.points) return;
    const i = this.selected;
    if ((e.key === 'Delete' || e.key === 'Backspace') && i > 0) {
      e.preventDefault();
      this.remove(i);
      return;
    }
    const step = e.shiftKey ? 5 : 1;
    const mv = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    if (mv && i >= 0) {
      e.preventDefault();
      this.points[i] = [round1(this.points[i][0] + mv[0]), round1(this.points[i][1] + mv[1])];
      this.changed();
    } else if ((e.key === ']' || e.key === '[' || e.key === 'n' || e.key === 'p') && this.points.length) {
      // next / previous target (plain Tab still leaves the canvas)
      e.preventDefault();
      const d = e.key === ']' || e.key === 'n' ? 1 : -1;
      this.selected = (Math.max(0, i) + d + this.points.length) % this.points.length;
      this.draw();
    } else if (/^[0-9]$/.test(e.key) && Number(e.key) < this.points.length) {
      // a target by its number (0: the start)
      e.preventDefault();
      this.selected = Number(e.key);
      this.draw();
    }
  }

  wheel(e) {
    e.preventDefault();
    const [sx, sy] = this.local(e);
    const [wx, wy] = this.toWorld(sx, sy);
    const f = Math.exp(-e.deltaY * 0.0015);
    this.view.scale = Math.max(0.05, Math.min(200, this.view.scale * f));
    this.view.ox = sx - wx * this.view.scale;
    this.view.oy = sy + wy * this.view.scale;
    this.draw();
  }

  changed() {
    this.draw();
    this.onPointsChanged(this.points.map((p) => [...p]));
  }

  /** Redraws everything (after a change of view, points or runs). */
  draw() {
    this.drawLayer();
    this.paint();
  }

  /** The car at the current time, on its own canvas (only where it was is cleared). */
  paint() {
    const c = this.carCtx;
    c.setTransform(1, 0, 0, 1, 0, 0);
    if (this.carBox) {
      const [x0, y0, x1, y1] = this.carBox;
      c.clearRect(x0 - 2, y0 - 2, x1 - x0 + 4, y1 - y0 + 4);
    }
    this.carBox = null;
    c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    const latest = this.runs[this.runs.length - 1];
    if (latest) this.carBox = this.drawCar(c, latest);
  }

  drawLayer() {
    const c = this.ctx;
    c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    c.clearRect(0, 0, this.w, this.h);
    c.fillStyle = '#fbfcfd';
    c.fillRect(0, 0, this.w, this.h);
    this.drawGrid(c);
    // target path
    if (this.points) {
      c.strokeStyle = '#adb5bd';
      c.setLineDash([6, 4]);
      c.lineWidth = 1.5;
      c.beginPath();
      this.points.forEach((p, i) => {
        const [x, y] = this.toScreen(p);
        i ? c.lineTo(x, y) : c.moveTo(x, y);
      });
      c.stroke();
      c.setLineDash([]);
    }
    // runs
    this.runs.forEach((r, k) => {
      const x = r.col('x_m');
      const y = r.col('y_m');
      if (!x.length) return;
      c.strokeStyle = r.color;
      c.setLineDash((r.dash ?? []).map((d) => d * UI.scale));
      c.lineWidth = UI.scale * (k === this.runs.length - 1 ? 2.5 : 1.5);
      c.globalAlpha = k === this.runs.length - 1 ? 1 : 0.7;
      c.beginPath();
      // points closer than half a pixel to the last one drawn add nothing visible (a sample
      // is 0.1-0.5 px at the usual zoom): skipped, the last point always drawn
      const { ox, oy, scale } = this.view;
      let px = ox + x[0] * scale;
      let py = oy - y[0] * scale;
      c.moveTo(px, py);
      for (let i = 1; i < x.length; i++) {
        const sx = ox + x[i] * scale;
        const sy = oy - y[i] * scale;
        if (i < x.length - 1 && Math.abs(sx - px) < 0.5 && Math.abs(sy - py) < 0.5) continue;
        c.lineTo(sx, sy);
        px = sx;
        py = sy;
      }
      c.stroke();
      c.setLineDash([]);
      c.globalAlpha = 1;
    });
    // targets, with the latest run's misses
    const latest = this.runs[this.runs.length - 1];
    if (this.points) {
      this.points.forEach((p, i) => {
        const [x, y] = this.toScreen(p);
        const miss = i > 0 && latest?.summary?.miss_m ? latest.summary.miss_m[i - 1] : undefined;
        const hit = miss !== undefined && miss <= this.hitRadiusM;
        // hit: a filled circle; missed: a diamond; not run yet: a ring (shape as well as colour)
        const r0 = UI.scale * (i === this.selected ? 8 : 6.5);
        c.beginPath();
        if (i > 0 && miss !== undefined && !hit) {
          c.moveTo(x, y - r0 * 1.25);
          c.lineTo(x + r0 * 1.25, y);
          c.lineTo(x, y + r0 * 1.25);
          c.lineTo(x - r0 * 1.25, y);
          c.closePath();
        } else c.arc(x, y, r0, 0, 2 * Math.PI);
        c.fillStyle = i === 0 ? '#495057' : miss === undefined ? '#fff' : hit ? '#2f9e44' : '#e03131';
        c.fill();
        c.strokeStyle = i === this.selected ? '#000' : miss === undefined && i > 0 ? '#e67700' : '#fff';
        c.lineWidth = 2 * UI.scale;
        c.stroke();
        c.fillStyle = '#212529';
        c.font = font(12);
        c.fillText(i === 0 ? 'start' : String(i), x + 9 * UI.scale, y - 8 * UI.scale);
        if (miss !== undefined && !hit && Number.isFinite(miss)) {
          c.fillStyle = '#c92a2a';
          c.fillText(`miss ${miss.toFixed(1)} m`, x + 9 * UI.scale, y + 14 * UI.scale);
        }
      });
      this.drawKey(c);
    }
  }

  /** The key to the targets' marks, bottom right. */
  drawKey(c) {
    const k = UI.scale;
    const items = [
      ['hit', '#2f9e44', 'circle'],
      ['missed', '#e03131', 'diamond'],
      ['not run yet', '#fff', 'ring'],
    ];
    c.font = font(11);
    const w = 190 * k;
    const x0 = this.w - w - 8;
    const y0 = this.h - 22 * k;
    c.fillStyle = 'rgba(255,255,255,0.85)';
    c.fillRect(x0 - 4, y0 - 12 * k, w, 20 * k);
    let x = x0;
    for (const [label, colour, shape] of items) {
      const r = 5 * k;
      c.beginPath();
      if (shape === 'diamond') {
        c.moveTo(x + r, y0 - r * 1.2);
        c.lineTo(x + 2.2 * r, y0);
        c.lineTo(x + r, y0 + r * 1.2);
        c.lineTo(x - 0.2 * r, y0);
        c.closePath();
      } else c.arc(x + r, y0, r, 0, 2 * Math.PI);
      c.fillStyle = colour;
      c.fill();
      c.strokeStyle = shape === 'ring' ? '#e67700' : '#fff';
      c.lineWidth = 1.5 * k;
      c.stroke();
      c.fillStyle = '#212529';
      c.fillText(label, x + 2.6 * r, y0 + 4 * k);
      x += c.measureText(label).width + 4 * r;
    }
  }

  drawGrid(c) {
    const s = this.view.scale;
    const nice = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
    const step = nice.find((n) => n * s >= 40) ?? 1000;
    const [x0, y1] = this.toWorld(0, 0);
    const [x1, y0] = this.toWorld(this.w, this.h);
    c.lineWidth = UI.scale;
    c.font = font(10);
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = this.toScreen([x, 0]);
      c.strokeStyle = x === 0 ? '#ced4da' : UI.projector ? '#ced4da' : '#eef0f2';
      c.beginPath();
      c.moveTo(sx, 0);
      c.lineTo(sx, this.h);
      c.stroke();
      c.fillStyle = UI.projector ? '#343a40' : '#6c757d';
      c.fillText(`${x}`, sx + 2, this.h - 4);
    }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = this.toScreen([0, y]);
      c.strokeStyle = y === 0 ? '#ced4da' : UI.projector ? '#ced4da' : '#eef0f2';
      c.beginPath();
      c.moveTo(0, sy);
      c.lineTo(this.w, sy);
      c.stroke();
      c.fillStyle = UI.projector ? '#343a40' : '#6c757d';
      c.fillText(`${y}`, 2, sy - 2);
    }
    // scale bar
    const len = step * s;
    c.strokeStyle = '#212529';
    c.lineWidth = 2;
    c.beginPath();
    c.moveTo(this.w - 20 - len, 20);
    c.lineTo(this.w - 20, 20);
    c.moveTo(this.w - 20 - len, 15);
    c.lineTo(this.w - 20 - len, 25);
    c.moveTo(this.w - 20, 15);
    c.lineTo(this.w - 20, 25);
    c.stroke();
    c.fillStyle = '#212529';
    c.font = font(11);
    c.fillText(`${step} m`, this.w - 20 - len / 2 - 12, 36);
  }

  drawCar(c, run) {
    const t = run.col('t_s');
    if (!t.length) return;
    const i = Math.max(0, Math.min(t.length - 1, Math.round(this.time / (t[1] - t[0] || 0.01))));
    const x = run.col('x_m')[i];
    const y = run.col('y_m')[i];
    const psi = (run.col('yaw_deg')[i] * Math.PI) / 180;
    const delta = (run.col('steer_deg')[i] * Math.PI) / 180;
    const v = this.vehicle ?? { a_m: 1.2, b_m: 1.3, track_front_m: 1.5, track_rear_m: 1.5 };
    const a = v.a_m;
    const b = v.b_m;
    const tf = v.track_front_m ?? 1.4;
    const tr = v.track_rear_m ?? 1.4;
    const wheelR = v.wheel_radius_m ?? 0.29;
    const [sx, sy] = this.toScreen([x, y]);
    // on a projector the car is drawn at least about 30 px long
    const s = this.view.scale * Math.max(1, UI.projector ? 30 / ((a + b + 0.7) * this.view.scale) : 1);
    // bounding box in device pixels (for clearing): the car's half-diagonal plus the arrow
    const reach = (Math.hypot(a + b, Math.max(tf, tr)) / 2 + a + 1.5) * s + 4;
    const box = [(sx - reach) * this.dpr, (sy - reach) * this.dpr, (sx + reach) * this.dpr, (sy + reach) * this.dpr];
    c.save();
    c.translate(sx, sy);
    c.rotate(-psi);
    c.scale(s, -s); // metres, y up
    const over = 0.35;
    c.fillStyle = run.color + '55';
    c.strokeStyle = run.color;
    c.lineWidth = 1.5 / s;
    c.beginPath();
    c.rect(-b - over, -Math.max(tf, tr) / 2 - 0.1, a + b + 2 * over, Math.max(tf, tr) + 0.2);
    c.fill();
    c.stroke();
    const wheel = (wx, wy, ang) => {
      c.save();
      c.translate(wx, wy);
      c.rotate(ang);
      c.fillStyle = '#212529';
      c.fillRect(-wheelR, -0.1, 2 * wheelR, 0.2);
      c.restore();
    };
    wheel(a, tf / 2, delta);
    wheel(a, -tf / 2, delta);
    wheel(-b, tr / 2, 0);
    wheel(-b, -tr / 2, 0);
    // heading arrow
    c.strokeStyle = '#212529';
    c.beginPath();
    c.moveTo(0, 0);
    c.lineTo(a + over + 0.6, 0);
    c.stroke();
    c.restore();
    return box;
  }

  /** The track with the car, as a PNG data URL. */
  toPng() {
    const out = document.createElement('canvas');
    out.width = this.canvas.width;
    out.height = this.canvas.height;
    const c = out.getContext('2d');
    c.drawImage(this.canvas, 0, 0);
    c.drawImage(this.carCanvas, 0, 0);
    return out.toDataURL('image/png');
  }
}

function round1(v) {
  return Math.round(v * 10) / 10;
}
