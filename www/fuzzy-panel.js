// The Fuzzy panel: pick or load a .fis, see every variable's membership functions, set the
// inputs with sliders and watch which rules fire how strongly, and a control surface for two
// inputs. All evaluation happens in the worker (the same engine the simulation uses).

const TERM_COLORS = ['#1f6feb', '#d9480f', '#2f9e44', '#9c36b5', '#e8590c', '#0c8599', '#c2255c', '#5c940d', '#364fc7'];

export class FuzzyPanel {
  constructor(root, bridge, { presets }) {
    this.root = root;
    this.bridge = bridge;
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
      cv.width = 260;
      cv.height = 90;
      const sl = el('input');
      sl.type = 'range';
      sl.min = v.range[0];
      sl.max = v.range[1];
      sl.step = (v.range[1] - v.range[0]) / 1000;
      sl.value = this.x[k];
      sl.dataset.testid = `fuzzy-slider-${k}`;
      sl.setAttribute('aria-label', `${v.name} value`);
      const val = el('span', 'fz-val');
      sl.oninput = () => {
        this.x[k] = Number(sl.value);
        this.evaluate();
      };
      box.append(el('div', 'fz-name', v.name), cv, sl, val);
      vars.append(box);
      this.sliders.push({ sl, val, cv, v });
      await this.drawCurves(cv, v, false, k);
    }
    for (const [k, v] of s.outputs.entries()) {
      const box = el('div', 'fz-var out');
      const cv = el('canvas');
      cv.width = 260;
      cv.height = 90;
      const val = el('span', 'fz-val');
      box.append(el('div', 'fz-name', `→ ${v.name}`), cv, val);
      vars.append(box);
      this.outVals.push({ cv, val, v });
      if (s.type === 'mamdani') await this.drawCurves(cv, v, true, k);
    }
    // rules
    const rules = el('table', 'fz-rules');
    rules.dataset.testid = 'fuzzy-rules';
    const head = el('tr');
    head.append(el('th', '', '#'), el('th', '', 'if'), el('th', '', 'then'), el('th', '', 'strength'));
    rules.append(head);
    this.ruleRows = s.rules.map((r, i) => {
      const tr = el('tr');
      const ifs = r.antecedent
        .map((ix, j) => (ix === 0 ? null : `${s.inputs[j].name} is ${ix < 0 ? 'not ' : ''}${s.inputs[j].terms[Math.abs(ix) - 1].name}`))
        .filter(Boolean)
        .join(r.or ? ' or ' : ' and ');
      const thens = r.consequent
        .map((ix, j) => (ix === 0 ? null : `${s.outputs[j].name} is ${ix < 0 ? 'not ' : ''}${s.outputs[j].terms[Math.abs(ix) - 1].name}`))
        .filter(Boolean)
        .join(', ');
      const bar = el('div', 'fz-bar-fill');
      const cell = el('td', 'fz-strength');
      const num = el('span');
      cell.append(bar, num);
      tr.append(el('td', '', String(i + 1)), el('td', '', ifs), el('td', '', thens), cell);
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

  async drawCurves(cv, v, output, k) {
    const n = 121;
    const { curves } = await this.bridge.request('fisCurves', { handle: 'panel', output, var: k, n });
    const c = cv.getContext('2d');
    c.clearRect(0, 0, cv.width, cv.height);
    const W = cv.width;
    const H = cv.height - 14;
    v.terms.forEach((t, j) => {
      c.strokeStyle = TERM_COLORS[j % TERM_COLORS.length];
      c.lineWidth = 1.5;
      c.beginPath();
      for (let i = 0; i < n; i++) {
        const px = (i / (n - 1)) * W;
        const py = H - curves[j * n + i] * (H - 10) + 2;
        i ? c.lineTo(px, py) : c.moveTo(px, py);
      }
      c.stroke();
    });
    c.fillStyle = '#495057';
    c.font = '10px system-ui, sans-serif';
    c.fillText(String(v.range[0]), 1, cv.height - 2);
    const hi = String(v.range[1]);
    c.fillText(hi, W - c.measureText(hi).width - 1, cv.height - 2);
    cv._base = c.getImageData(0, 0, cv.width, cv.height);
    cv.title = v.terms.map((t) => t.name).join(', ');
  }

  markValue(cv, v, x) {
    const c = cv.getContext('2d');
    if (cv._base) c.putImageData(cv._base, 0, 0);
    const px = ((x - v.range[0]) / (v.range[1] - v.range[0])) * cv.width;
    c.strokeStyle = '#e03131';
    c.lineWidth = 2;
    c.beginPath();
    c.moveTo(px, 0);
    c.lineTo(px, cv.height - 14);
    c.stroke();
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
      r.num.textContent = f > 0 ? f.toFixed(3) : '';
      r.tr.classList.toggle('firing', f > 0);
      r.tr.dataset.strength = f;
    });
  }

  async drawSurface(ix, iy, out) {
    const grid = 41;
    const { z } = await this.bridge.request('fisSurface', { handle: 'panel', ix, iy, out, grid, base: this.x });
    const c = this.surfCanvas.getContext('2d');
    const [lo, hi] = this.desc.outputs[out].range;
    const cell = this.surfCanvas.width / grid;
    for (let j = 0; j < grid; j++)
      for (let i = 0; i < grid; i++) {
        const t = (z[j * grid + i] - lo) / (hi - lo);
        c.fillStyle = heat(t);
        c.fillRect(i * cell, this.surfCanvas.height - (j + 1) * cell, cell + 1, cell + 1);
      }
    const xs = this.desc.inputs;
    this.surfLegend.textContent = `x: ${xs[ix].name} [${xs[ix].range.join(', ')}], y: ${xs[iy].name} [${xs[iy].range.join(', ')}]; colour: ${this.desc.outputs[out].name} from ${lo} (blue) to ${hi} (red); other inputs at the slider values`;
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
function fmt(v) {
  return Number.isFinite(v) ? (Math.abs(v) >= 100 ? v.toFixed(1) : v.toPrecision(4)) : String(v);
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
