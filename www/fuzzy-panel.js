// The Fuzzy panel: pick or load a .fis, see every variable's membership functions, set the
// inputs with sliders and watch which rules fire how strongly, and a control surface for two
// inputs. All evaluation happens in the worker (the same engine the simulation uses).

const TERM_COLORS = ['#1f6feb', '#d9480f', '#2f9e44', '#9c36b5', '#e8590c', '#0c8599', '#c2255c', '#5c940d', '#364fc7'];

/** Where a variable's terms are: the span of their break points inside the range (shoulders
 * that run out to the range's ends left out), widened a little; the whole range if the terms
 * fill it. A ±360° Error1 whose terms lie within ±18° is then drawn over about ±22°. */
export function termSpan(v) {
  const [lo, hi] = v.range;
  const inner = v.terms
    .flatMap((t) => (t.type === 'constant' || t.type === 'linear' ? [] : t.params))
    .filter((p) => Number.isFinite(p) && p > lo && p < hi);
  if (inner.length < 2) return [lo, hi];
  let a = Math.min(...inner);
  let b = Math.max(...inner);
  const pad = 0.2 * (b - a || hi - lo);
  a = Math.max(lo, a - pad);
  b = Math.min(hi, b + pad);
  return b - a < 0.02 * (hi - lo) ? [lo, hi] : [a, b];
}

export class FuzzyPanel {
  constructor(root, bridge, { presets, variables = {} }) {
    this.root = root;
    this.bridge = bridge;
    // the pilot's variables' units and meanings, by name
    this.units = Object.fromEntries(Object.entries(variables).map(([n, v]) => [n, v.unit]));
    this.meanings = Object.fromEntries(Object.entries(variables).map(([n, v]) => [n, v.meaning]));
    this.presets = presets; // {name: text}
    this.desc = null;
    this.x = [];
    this.follow = true;
    this.build();
  }

  build() {
    this.root.replaceChildren();
    const bar = el('div', 'fz-bar');
    this.pick = el('select');
    this.pick.setAttribute('aria-label', 'Fuzzy system');
    this.pick.dataset.testid = 'fuzzy-pick';
    for (const n of Object.keys(this.presets)) this.pick.append(opt(n, n));
    this.pick.onchange = () => this.load(this.presets[this.pick.value], this.pick.value);
    const file = el('input');
    file.type = 'file';
    file.accept = '.fis,text/plain';
    file.dataset.testid = 'fuzzy-file';
    file.setAttribute('aria-label', 'Load a .fis file');
    file.onchange = async () => {
      const f = file.files?.[0];
      if (!f) return;
      const text = await f.text();
      this.presets[f.name] = text;
      this.pick.append(opt(f.name, f.name));
      this.pick.value = f.name;
      this.load(text, f.name);
    };
    const followL = el('label');
    this.followBox = el('input');
    this.followBox.type = 'checkbox';
    this.followBox.checked = this.follow;
    this.followBox.onchange = () => (this.follow = this.followBox.checked);
    followL.append(this.followBox, document.createTextNode(' follow playback'));
    bar.append(label('System', this.pick), label('or load .fis', file), followL);
    this.msg = el('div', 'fz-msg');
    this.msg.setAttribute('role', 'status');
    this.body = el('div', 'fz-body');
    this.root.append(bar, this.msg, this.body);
  }

  async load(text, name) {
    this.msg.textContent = `loading ${name}…`;
    this.msg.className = 'fz-msg';
    try {
      const { description } = await this.bridge.request('fisDescribe', { text });
      if (!description.ok) {
        this.desc = null;
        this.body.replaceChildren();
        this.msg.className = 'fz-msg error';
        this.msg.textContent = `${name} has ${description.problems.length} problem(s):\n` + description.problems.map((p) => (p.line ? `line ${p.line}: ` : '') + p.message).join('\n');
        return;
      }
      await this.bridge.request('fisLoad', { text, handle: 'panel' });
      this.desc = description.system;
      const s = this.desc;
      this.x = s.inputs.map((v) => (v.range[0] + v.range[1]) / 2);
      this.msg.textContent = `${s.name || name}: ${s.type}, ${s.inputs.length} inputs, ${s.outputs.length} outputs, ${s.rules.length} rules`;
      await this.render();
    } catch (e) {
      this.msg.className = 'fz-msg error';
      this.msg.textContent = String(e.message ?? e);
    }
  }

  async render() {
    const s = this.desc;
    this.body.replaceChildren();
    const vars = el('div', 'fz-vars');
    this.sliders = [];
    this.outVals = [];
    for (const [k, v] of s.inputs.entries()) {
      const box = el('div', 'fz-var');
      const cv = el('canvas');
      cv.width = 300;
      cv.height = 120;
      const span = termSpan(v);
      const sl = el('input');
      sl.type = 'range';
      sl.min = span[0];
      sl.max = span[1];
      sl.step = (span[1] - span[0]) / 1000;
      sl.value = this.x[k];
      sl.dataset.testid = `fuzzy-slider-${k}`;
      sl.setAttribute('aria-label', `${v.name} value`);
      const val = el('span', 'fz-val');
      sl.oninput = () => {
        this.x[k] = Number(sl.value);
        this.evaluate();
      };
      const nameEl = el('div', 'fz-name', this.nameOf(v));
      if (this.meanings[v.name]) nameEl.title = this.meanings[v.name];
      box.append(nameEl, cv, sl, val);
      vars.append(box);
      this.sliders.push({ sl, val, cv, v, span });
      await this.drawCurves(cv, v, false, k);
    }
    for (const [k, v] of s.outputs.entries()) {
      const box = el('div', 'fz-var out');
      const cv = el('canvas');
      cv.width = 300;
      cv.height = 120;
      const val = el('span', 'fz-val');
      const nameEl = el('div', 'fz-name', `→ ${this.nameOf(v)}`);
      if (this.meanings[v.name]) nameEl.title = this.meanings[v.name];
      box.append(nameEl, cv, val);
      vars.append(box);
      this.outVals.push({ cv, val, v, span: termSpan(v) });
      if (s.type === 'mamdani') await this.drawCurves(cv, v, true, k);
    }
    // rules
    const rules = el('table', 'fz-rules');
    rules.dataset.testid = 'fuzzy-rules';
    const head = el('tr');
    head.append(el('th', '', '#'), el('th', '', 'rule (MATLAB verbose form)'), el('th', '', 'strength'));
    rules.append(head);
    this.ruleRows = s.rules.map((r, i) => {
      const tr = el('tr');
      const text = verbose(s, r, i);
      const bar = el('div', 'fz-bar-fill');
      const cell = el('td', 'fz-strength');
      const num = el('span');
      cell.append(bar, num);
      const t = el('td', 'fz-rule', text);
      t.title = text;
      tr.append(el('td', '', String(i + 1)), t, cell);
      tr.dataset.rule = i;
      rules.append(tr);
      return { tr, bar, num };
    });
    // surface
    const surf = el('div', 'fz-surface');
    const sx = el('select');
    const sy = el('select');
    const so = el('select');
    s.inputs.forEach((v, i) => {
      sx.append(opt(i, v.name));
      sy.append(opt(i, v.name));
    });
    s.outputs.forEach((v, i) => so.append(opt(i, v.name)));
    sy.value = s.inputs.length > 1 ? 1 : 0;
    this.surfCanvas = el('canvas');
    this.surfCanvas.width = 240;
    this.surfCanvas.height = 240;
    this.surfCanvas.setAttribute('aria-label', 'Control surface heat map');
    const draw = () => this.drawSurface(Number(sx.value), Number(sy.value), Number(so.value));
    sx.onchange = sy.onchange = so.onchange = draw;
    surf.append(el('div', 'fz-name', 'Control surface'), label('x', sx), label('y', sy), label('output', so), this.surfCanvas);
    this.surfLegend = el('div', 'fz-legend');
    surf.append(this.surfLegend);
    const lower = el('div', 'fz-lower');
    const rulesBox = el('div', 'fz-rules-box');
    rulesBox.append(rules);
    lower.append(rulesBox, surf);
    this.body.append(vars, lower);
    await this.evaluate();
    draw();
  }

  /** A variable's name with the unit the pilot gives it. */
  nameOf(v) {
    const u = this.units[v.name];
    return u ? `${v.name} (${u})` : v.name;
  }

  async drawCurves(cv, v, output, k) {
    const n = 161;
    const [lo, hi] = termSpan(v);
    const { curves } = await this.bridge.request('fisCurves', { handle: 'panel', output, var: k, n, lo, hi });
    const c = cv.getContext('2d');
    c.clearRect(0, 0, cv.width, cv.height);
    const L = 22; // room for the 0-1 axis
    const W = cv.width - L - 4;
    const top = 14;
    const H = cv.height - 16 - top;
    const px = (i) => L + (i / (n - 1)) * W;
    const py = (mu) => top + H - mu * H;
    // the membership axis, 0 to 1, and the grid
    c.strokeStyle = '#ced4da';
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(L, py(0));
    c.lineTo(L + W, py(0));
    c.moveTo(L, py(1));
    c.lineTo(L + W, py(1));
    c.stroke();
    c.fillStyle = '#495057';
    c.font = '10px system-ui, sans-serif';
    c.fillText('1', L - 9, py(1) + 4);
    c.fillText('0', L - 9, py(0) + 4);
    v.terms.forEach((t, j) => {
      const colour = TERM_COLORS[j % TERM_COLORS.length];
      c.strokeStyle = colour;
      c.lineWidth = 1.5;
      c.beginPath();
      let peak = 0;
      for (let i = 0; i < n; i++) {
        const mu = curves[j * n + i];
        if (mu > curves[j * n + peak]) peak = i;
        i ? c.lineTo(px(i), py(mu)) : c.moveTo(px(i), py(mu));
      }
      c.stroke();
      // the term's name at its peak (alternately above the plot and inside it, to keep
      // neighbours apart)
      c.fillStyle = colour;
      const name = t.name;
      const w = c.measureText(name).width;
      const x = Math.max(L, Math.min(L + W - w, px(peak) - w / 2));
      c.fillText(name, x, j % 2 ? top + 10 : top - 3);
    });
    c.fillStyle = '#495057';
    const lo_s = fmt(lo);
    const hi_s = fmt(hi);
    c.fillText(lo_s, L, cv.height - 3);
    c.fillText(hi_s, L + W - c.measureText(hi_s).width, cv.height - 3);
    const unit = this.units[v.name];
    if (unit) {
      const u = unit.split(',')[0];
      c.fillText(u, L + W / 2 - c.measureText(u).width / 2, cv.height - 3);
    }
    cv._base = c.getImageData(0, 0, cv.width, cv.height);
    cv._plot = { L, W, lo, hi, top, H };
    cv.title = `${this.nameOf(v)}: terms ${v.terms.map((t) => t.name).join(', ')}; drawn over ${lo_s} to ${hi_s} (range ${v.range.join(' to ')})`;
    cv.setAttribute('aria-label', cv.title);
  }

  markValue(cv, v, x) {
    const c = cv.getContext('2d');
    if (cv._base) c.putImageData(cv._base, 0, 0);
    const p = cv._plot;
    if (!p) return;
    // outside the drawn span: a mark at the edge
    const at = Math.max(0, Math.min(1, (x - p.lo) / (p.hi - p.lo)));
    const px = p.L + at * p.W;
    c.strokeStyle = '#e03131';
    c.lineWidth = 2;
    c.setLineDash(at === 0 || at === 1 ? [3, 3] : []);
    c.beginPath();
    c.moveTo(px, p.top);
    c.lineTo(px, p.top + p.H);
    c.stroke();
    c.setLineDash([]);
  }

  async evaluate() {
    if (!this.desc) return;
    const { y, firing } = await this.bridge.request('fisEval', { handle: 'panel', x: this.x });
    this.sliders.forEach(({ sl, val, cv, v }, k) => {
      sl.value = this.x[k];
      val.textContent = fmt(this.x[k]);
      this.markValue(cv, v, this.x[k]);
    });
    this.outVals.forEach(({ cv, val, v }, k) => {
      val.textContent = fmt(y[k]);
      this.markValue(cv, v, y[k]);
    });
    firing.forEach((f, i) => {
      const r = this.ruleRows[i];
      r.bar.style.width = `${Math.round(f * 100)}%`;
      r.num.textContent = f > 0 ? fmt(f) : '';
      r.tr.classList.toggle('firing', f > 0);
      r.tr.dataset.strength = f;
    });
  }

  async drawSurface(ix, iy, out) {
    const grid = 41;
    const xs = this.desc.inputs;
    const [sx, sy] = [termSpan(xs[ix]), termSpan(xs[iy])];
    const { z } = await this.bridge.request('fisSurface', { handle: 'panel', ix, iy, out, grid, base: this.x, span: [...sx, ...sy] });
    const c = this.surfCanvas.getContext('2d');
    const [lo, hi] = this.desc.outputs[out].range;
    const cell = this.surfCanvas.width / grid;
    for (let j = 0; j < grid; j++)
      for (let i = 0; i < grid; i++) {
        const t = (z[j * grid + i] - lo) / (hi - lo);
        c.fillStyle = heat(t);
        c.fillRect(i * cell, this.surfCanvas.height - (j + 1) * cell, cell + 1, cell + 1);
      }
    this.surfLegend.textContent = `x: ${this.nameOf(xs[ix])} from ${fmt(sx[0])} to ${fmt(sx[1])}, y: ${this.nameOf(xs[iy])} from ${fmt(sy[0])} to ${fmt(sy[1])}; colour: ${this.nameOf(this.desc.outputs[out])} from ${fmt(lo)} (blue) to ${fmt(hi)} (red); the other inputs at their slider values`;
  }

  /** Called with the channels at the animation time of a path run. */
  followInputs(values) {
    if (!this.follow || !this.desc) return;
    let changed = false;
    this.desc.inputs.forEach((v, k) => {
      if (values[v.name] !== undefined && Number.isFinite(values[v.name])) {
        this.x[k] = values[v.name];
        changed = true;
      }
    });
    if (changed) this.evaluate();
  }
}

function heat(t) {
  t = Math.max(0, Math.min(1, t));
  const r = Math.round(255 * Math.min(1, 2 * t));
  const b = Math.round(255 * Math.min(1, 2 * (1 - t)));
  const g = Math.round(255 * (1 - Math.abs(2 * t - 1)) * 0.85);
  return `rgb(${r},${g},${b})`;
}
/** A value rounded for reading: 4 significant digits, and 0 for what is 0 to rounding. */
function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  if (Math.abs(v) < 1e-9) return '0';
  return String(Number(v.toPrecision(4)));
}

/** A rule as MATLAB's showrule writes it (verbose): "If (E1 is Z) and (E2 is not N) then (S is L) (1)". */
function verbose(s, r, i) {
  const part = (vars, ix, j) => `(${vars[j].name} is ${ix < 0 ? 'not ' : ''}${vars[j].terms[Math.abs(ix) - 1].name})`;
  const ifs = r.antecedent.map((ix, j) => (ix === 0 ? null : part(s.inputs, ix, j))).filter(Boolean).join(r.or ? ' or ' : ' and ');
  const thens = r.consequent.map((ix, j) => (ix === 0 ? null : part(s.outputs, ix, j))).filter(Boolean).join(', ');
  return `${i + 1}. If ${ifs} then ${thens} (${fmt(r.weight)})`;
}
function el(tag, cls = '', text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
function opt(v, t) {
  const o = document.createElement('option');
  o.value = v;
  o.textContent = t;
  return o;
}
function label(text, input) {
  const l = el('label', 'fz-label');
  l.append(document.createTextNode(text + ' '), input);
  return l;
}
