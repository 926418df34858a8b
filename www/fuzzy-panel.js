// The Fuzzy panel: pick or load a .fis, see and edit every variable's membership functions
// (drag a break point, type the parameters, add, remove, rename and retype terms, change a
// range), edit the rules and the methods, set the inputs with sliders and watch which rules
// fire, a control surface for two inputs, undo and redo; drive the car with the edited system,
// download it, and tune it (fuzzy-tune.js). Every edit is checked in the worker by the reader of
// `handsim fis check`; all evaluation happens there too (the engine the simulation uses).
import { TunePanel } from './fuzzy-tune.js';
import { el, td, opt, label, button, fmt } from './dom.js';

const TERM_COLORS = ['#1f6feb', '#d9480f', '#2f9e44', '#9c36b5', '#e8590c', '#0c8599', '#c2255c', '#5c940d', '#364fc7'];
const UNDO_LIMIT = 200;

/** Where a variable's terms are: the span of their break points inside the range (shoulders
 * that run out to the range's ends, or nearly, left out), widened a little; the whole range if the terms
 * fill it. A ±360° Error1 whose terms lie within ±18° is then drawn over about ±22°. */
export function termSpan(v) {
  const [lo, hi] = v.range;
  const inner = v.terms
    .flatMap((t) => (t.type === 'constant' || t.type === 'linear' ? [] : t.params))
    // a shoulder's break points near a range end (within 5 % of it) count as at the end
    .filter((p) => Number.isFinite(p) && p > lo + 0.05 * (hi - lo) && p < hi - 0.05 * (hi - lo));
  if (inner.length < 2) return [lo, hi];
  let a = Math.min(...inner);
  let b = Math.max(...inner);
  const pad = 0.2 * (b - a || hi - lo);
  a = Math.max(lo, a - pad);
  b = Math.min(hi, b + pad);
  return b - a < 0.02 * (hi - lo) ? [lo, hi] : [a, b];
}

export class FuzzyPanel {
  /** host: {drive(text, name), scenario(), workers(), showBest(text), status(msg, kind)} from the page */
  constructor(root, bridge, { presets, variables = {}, options, tuneOptions, host = {} }) {
    this.root = root;
    this.bridge = bridge;
    // the pilot's variables' units and meanings, by name
    this.units = Object.fromEntries(Object.entries(variables).map(([n, v]) => [n, v.unit]));
    this.meanings = Object.fromEntries(Object.entries(variables).map(([n, v]) => [n, v.meaning]));
    this.presets = presets; // {name: text}
    this.options = options; // the core's methods and membership function types
    this.tuneOptions = tuneOptions; // the core's searches and the cost's default miss penalty
    this.types = Object.fromEntries((options?.types ?? []).map((t) => [t.name, t]));
    this.host = host;
    this.desc = null; // the system being edited (possibly invalid)
    this.text = ''; // the last valid system as .fis text
    this.problems = [];
    this.undo = [];
    this.redo = [];
    this.before = null; // {desc} drawn dashed: the system before a tuning
    this.fullRange = new Set(); // variables drawn over their whole range
    this.openEditors = new Set(); // variables whose term editor is open
    this.frozen = new Map(); // variable key -> span kept while a break point is dragged
    this.x = [];
    this.follow = true;
    this.checking = null; // the check in flight, and the latest edit waiting for it
    this.waiting = null;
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
    file.accept = '.fis,.fll,.fcl,text/plain';
    file.dataset.testid = 'fuzzy-file';
    file.setAttribute('aria-label', 'Load a fuzzy system: MATLAB .fis, fuzzylite .fll or IEC 61131-7 .fcl');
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
    bar.append(label('System', this.pick), label('or load .fis, .fll, .fcl', file), followL);

    // the editor's actions
    const act = el('div', 'fz-bar fz-actions');
    this.undoBtn = button('Undo', 'fuzzy-undo', 'Undo the last edit (Ctrl+Z)', () => this.step(-1));
    this.redoBtn = button('Redo', 'fuzzy-redo', 'Redo (Ctrl+Y)', () => this.step(1));
    this.driveBtn = button('Drive with this system', 'fuzzy-drive', 'Run the scenario with this system as the Fuzzy Pilot\'s (driver.fis), beside the run before', () => this.drive());
    this.driveBtn.className = 'primary';
    this.downloadBtn = button('Download .fis', 'fuzzy-download', 'Save the system as a MATLAB .fis file', () => this.download());
    this.downloadFll = button('.fll', 'fuzzy-download-fll', 'Save the system as fuzzylite FLL', () => this.download('fll'));
    this.downloadFll.className = 'small';
    this.state = el('span', 'unit');
    this.state.dataset.testid = 'fuzzy-state';
    act.append(this.undoBtn, this.redoBtn, this.driveBtn, this.downloadBtn, this.downloadFll, this.state);
    this.methods = el('div', 'fz-bar fz-methods');
    this.msg = el('div', 'fz-msg');
    this.msg.setAttribute('role', 'status');
    this.problemBox = el('div', 'fz-problems');
    this.problemBox.dataset.testid = 'fuzzy-problems';
    this.problemBox.setAttribute('role', 'alert');
    this.tune = new TunePanel(this);
    this.body = el('div', 'fz-body');
    this.root.append(bar, act, this.methods, this.msg, this.problemBox, this.tune.root, this.body);
    // undo and redo from the keyboard while the panel is shown (focus in it or on the page's
    // body), except inside a field being typed in
    document.addEventListener('keydown', (e) => {
      if (!(e.ctrlKey || e.metaKey) || this.root.hidden || !this.desc) return;
      if (e.target !== document.body && !this.root.contains(e.target)) return;
      const k = e.key.toLowerCase();
      const typing = e.target.matches?.('input[type=text], input[type=number]') && e.target.value !== e.target.dataset.committed;
      if (typing) return;
      if (k === 'z' && !e.shiftKey) {
        e.preventDefault();
        this.step(-1);
      } else if (k === 'y' || (k === 'z' && e.shiftKey)) {
        e.preventDefault();
        this.step(1);
      }
    });
    this.updateActions();
  }

  async load(text, name) {
    this.msg.textContent = `loading ${name}…`;
    this.msg.className = 'fz-msg';
    try {
      const { description } = await this.bridge.request('fisDescribe', { text });
      if (!description.ok) {
        this.desc = null;
        this.body.replaceChildren();
        this.methods.replaceChildren();
        this.msg.className = 'fz-msg error';
        this.msg.textContent = `${name} has ${description.problems.length} problem(s):\n` + description.problems.map((p) => (p.line ? `line ${p.line}: ` : '') + p.message).join('\n');
        this.updateActions();
        return;
      }
      this.name = name;
      this.undo = [];
      this.redo = [];
      this.before = null;
      this.fullRange.clear();
      this.desc = description.system;
      this.x = this.desc.inputs.map((v) => (v.range[0] + v.range[1]) / 2);
      this.warnings = description.warnings ?? [];
      await this.check(true);
    } catch (e) {
      this.msg.className = 'fz-msg error';
      this.msg.textContent = String(e.message ?? e);
    }
  }

  /** A copy of the system to change; `commit` it. */
  draft() {
    return structuredClone(this.desc);
  }

  /** Makes `next` the system (an undoable step) and checks it; `full` re-renders the editor. */
  async commit(next, { full = true, record = true } = {}) {
    if (record) {
      this.undo.push(JSON.stringify(this.desc));
      if (this.undo.length > UNDO_LIMIT) this.undo.shift();
      this.redo = [];
    }
    this.desc = next;
    this.warnings = []; // they were the file's
    await this.check(full);
  }

  /** Undo (-1) or redo (+1). */
  async step(dir) {
    const [from, to] = dir < 0 ? [this.undo, this.redo] : [this.redo, this.undo];
    if (!from.length || !this.desc) return;
    to.push(JSON.stringify(this.desc));
    this.desc = JSON.parse(from.pop());
    await this.check(true);
  }

  /** Checks the system in the worker; a valid one becomes the engine's and is redrawn. While a
   * check runs, only the latest edit waits for the next one (a drag sends many). */
  async check(full) {
    if (this.checking) {
      this.waiting = { full: full || this.waiting?.full };
      return this.checking;
    }
    this.checking = (async () => {
      try {
        const { result } = await this.bridge.request('fisEdit', { system: this.desc });
        this.problems = result.problems;
        if (result.ok) {
          // the reader's own numbers (a typed "0.50" reads back 0.5)
          const dragging = this.frozen.size > 0;
          if (!dragging) this.desc = result.system;
          this.text = result.text;
          await this.bridge.request('fisLoad', { text: this.text, handle: 'panel' });
        }
        this.valid = result.ok;
        this.showState();
        if (full) await this.render();
        else await this.redraw();
      } catch (e) {
        this.msg.className = 'fz-msg error';
        this.msg.textContent = String(e.message ?? e);
      }
    })();
    await this.checking;
    this.checking = null;
    if (this.waiting) {
      const w = this.waiting;
      this.waiting = null;
      await this.check(w.full);
    }
  }

  showState() {
    const s = this.desc;
    this.msg.className = 'fz-msg';
    this.msg.textContent = `${s.name || this.name}: ${s.type}, ${s.inputs.length} inputs, ${s.outputs.length} outputs, ${s.rules.length} rules`;
    // what the file's reading warned about (read as MATLAB reads it, but doubtful)
    for (const w of this.warnings ?? []) this.msg.textContent += `\nwarning, line ${w.line}: ${w.message}`;
    this.problemBox.replaceChildren();
    if (this.problems.length) {
      const head = el('div', 'fz-problem-head', `${this.problems.length} problem${this.problems.length === 1 ? '' : 's'} (the plots show the last valid system):`);
      const ul = el('ul');
      for (const p of this.problems) ul.append(el('li', '', p.place ? `${p.place}: ${p.message}` : p.message));
      this.problemBox.append(head, ul);
    }
    this.problemBox.hidden = !this.problems.length;
    this.updateActions();
  }

  updateActions() {
    const ok = !!this.desc && this.valid;
    this.undoBtn.disabled = !this.undo.length;
    this.redoBtn.disabled = !this.redo.length;
    this.driveBtn.disabled = !ok;
    this.downloadBtn.disabled = !ok;
    if (this.downloadFll) this.downloadFll.disabled = !ok;
    this.tune?.enable(ok);
    this.state.textContent = !this.desc ? '' : this.undo.length ? `${this.undo.length} edit${this.undo.length === 1 ? '' : 's'}` : 'unchanged';
  }

  async drive() {
    if (!this.valid) return;
    await this.host.drive?.(this.text, this.desc.name || this.name);
  }

  /** Saves the system as .fis (as it is checked) or as fuzzylite FLL (written by the core). */
  async download(format = 'fis') {
    if (!this.valid) return;
    const text = format === 'fis' ? this.text : (await this.bridge.request('fisConvert', { text: this.text, to: format })).text;
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    a.download = `${(this.desc.name || 'system').replace(/[^\w.-]+/g, '_')}.${format}`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  /** Shows `text` (a tuned system) as an undoable edit, with `beforeDesc` drawn dashed. */
  async openTuned(text, beforeDesc) {
    const { description } = await this.bridge.request('fisDescribe', { text });
    if (!description.ok) throw new Error(description.problems.map((p) => p.message).join('; '));
    this.before = { desc: beforeDesc };
    await this.bridge.request('fisLoad', { text: await this.textOf(beforeDesc), handle: 'before' });
    await this.commit(description.system);
  }

  async textOf(desc) {
    const { result } = await this.bridge.request('fisEdit', { system: desc });
    if (!result.ok) throw new Error('the system before has problems');
    return result.text;
  }

  // ------------------------------------------------------------------ the editor's view

  async render() {
    const s = this.desc;
    if (!s) return;
    const focus = document.activeElement?.dataset?.key;
    this.renderMethods();
    this.body.replaceChildren();
    const vars = el('div', 'fz-vars');
    this.sliders = [];
    this.outVals = [];
    this.canvases = [];
    for (const [k, v] of s.inputs.entries()) {
      const box = el('div', 'fz-var');
      const cv = el('canvas');
      cv.width = 300;
      cv.height = 120;
      const span = this.spanOf('in', k);
      const sl = el('input');
      sl.type = 'range';
      sl.min = span[0];
      sl.max = span[1];
      sl.step = (span[1] - span[0]) / 1000;
      sl.value = this.x[k] ?? (v.range[0] + v.range[1]) / 2;
      sl.dataset.testid = `fuzzy-slider-${k}`;
      sl.setAttribute('aria-label', `${v.name} value`);
      const val = el('span', 'fz-val');
      sl.oninput = () => {
        this.x[k] = Number(sl.value);
        this.evaluate();
      };
      const nameEl = el('div', 'fz-name', this.nameOf(v));
      if (this.meanings[v.name]) nameEl.title = this.meanings[v.name];
      box.append(nameEl, cv, sl, val, this.varEditor('inputs', k));
      vars.append(box);
      this.sliders.push({ sl, val, cv, v, k });
      this.canvases.push({ cv, side: 'inputs', k });
    }
    for (const [k, v] of s.outputs.entries()) {
      const box = el('div', 'fz-var out');
      const cv = el('canvas');
      cv.width = 300;
      cv.height = 120;
      const val = el('span', 'fz-val');
      const nameEl = el('div', 'fz-name', `→ ${this.nameOf(v)}`);
      if (this.meanings[v.name]) nameEl.title = this.meanings[v.name];
      box.append(nameEl, cv, val, this.varEditor('outputs', k));
      vars.append(box);
      this.outVals.push({ cv, val, v, k });
      this.canvases.push({ cv, side: 'outputs', k });
    }
    for (const c of this.canvases) this.dragHandles(c);
    const lower = el('div', 'fz-lower');
    const rulesBox = el('div', 'fz-rules-box');
    rulesBox.append(this.ruleTable());
    const addRule = button('+ rule', 'fuzzy-add-rule', 'Add a rule (every input "any", the first term of every output)', () => {
      const d = this.draft();
      d.rules.push({ antecedent: d.inputs.map(() => 0), consequent: d.outputs.map((o) => (o.terms.length ? 1 : 0)), weight: 1, or: false });
      this.commit(d);
    });
    const rulesCol = el('div', 'fz-rules-col');
    rulesCol.append(rulesBox, addRule);
    lower.append(rulesCol, this.surfaceBox());
    this.body.append(vars, lower);
    await this.redraw();
    if (focus) this.root.querySelector(`[data-key="${CSS.escape(focus)}"]`)?.focus();
  }

  /** What the engine shows: the curves, the slider marks, the firing strengths and the surface. */
  async redraw() {
    if (!this.canvases) return;
    for (const { cv, side, k } of this.canvases) {
      const v = this.desc[side][k];
      if (side === 'outputs' && this.desc.type !== 'mamdani') continue;
      await this.drawCurves(cv, v, side === 'outputs', k);
    }
    this.sliders.forEach(({ sl, k }) => {
      const span = this.spanOf('in', k);
      sl.min = span[0];
      sl.max = span[1];
      sl.step = (span[1] - span[0]) / 1000;
    });
    await this.evaluate();
    await this.drawSurface();
  }

  spanOf(side, k) {
    const key = vkey(side, k);
    if (this.frozen.has(key)) return this.frozen.get(key);
    const v = (key.startsWith('in') ? this.desc.inputs : this.desc.outputs)[k];
    return this.fullRange.has(key) ? v.range : termSpan(v);
  }

  renderMethods() {
    const s = this.desc;
    const m = this.options?.methods;
    this.methods.replaceChildren();
    if (!m) return;
    const pick = (key, label_, values, title) => {
      const sel = el('select');
      sel.dataset.testid = `fuzzy-method-${key}`;
      sel.dataset.key = `method-${key}`;
      for (const v of values) sel.append(opt(v, v));
      sel.value = s.methods[key];
      sel.title = title;
      sel.onchange = () => {
        const d = this.draft();
        d.methods[key] = sel.value;
        this.commit(d);
      };
      this.methods.append(label(label_, sel));
    };
    pick('and', 'and', m.and, 'AND of a rule\'s antecedents: min or the product');
    pick('or', 'or', m.or, 'OR of a rule\'s antecedents: max or the probabilistic sum');
    pick('imp', 'implication', m.imp, 'how a rule\'s strength shapes its consequent: clip (min) or scale (prod)');
    pick('agg', 'aggregation', m.agg, 'how the rules\' consequents combine');
    pick('defuzz', 'defuzzification', s.type === 'sugeno' ? m.defuzz_sugeno : m.defuzz_mamdani, 'how the aggregated set becomes one number');
  }

  /** A variable's range, whole-range toggle and its terms: name, type, parameters. */
  varEditor(side, k) {
    const v = this.desc[side][k];
    const key = vkey(side, k);
    const box = el('details', 'fz-edit');
    // kept open across the re-render that follows each edit
    box.open = this.openEditors.has(key);
    box.ontoggle = () => (box.open ? this.openEditors.add(key) : this.openEditors.delete(key));
    const sum = el('summary', '', 'edit terms and range');
    sum.dataset.testid = `fuzzy-edit-${side}-${k}`;
    box.append(sum);
    const range = el('div', 'fz-range');
    const lo = numberField(v.range[0], `${side}-${k}-range-lo`, `${v.name} range from`);
    const hi = numberField(v.range[1], `${side}-${k}-range-hi`, `${v.name} range to`);
    const setRange = () => {
      const d = this.draft();
      d[side][k].range = [Number(lo.value), Number(hi.value)];
      this.commit(d);
    };
    lo.onchange = hi.onchange = setRange;
    const whole = el('input');
    whole.type = 'checkbox';
    whole.checked = this.fullRange.has(key);
    whole.dataset.testid = `fuzzy-whole-${side}-${k}`;
    whole.onchange = () => {
      if (whole.checked) this.fullRange.add(key);
      else this.fullRange.delete(key);
      this.redraw();
    };
    const wholeL = el('label', '', '');
    wholeL.append(whole, document.createTextNode(' whole range'));
    wholeL.title = 'Draw the whole range instead of where the terms are';
    range.append(document.createTextNode('range '), lo, document.createTextNode(' to '), hi, wholeL);
    box.append(range);
    const table = el('table', 'fz-terms');
    table.dataset.testid = `fuzzy-terms-${side}-${k}`;
    const sugenoOut = side === 'outputs' && this.desc.type === 'sugeno';
    const types = (this.options?.types ?? []).filter((t) => (sugenoOut ? t.sugeno_only : !t.sugeno_only));
    v.terms.forEach((t, j) => {
      const tr = el('tr');
      const sw = el('td', 'fz-swatch');
      sw.style.background = TERM_COLORS[j % TERM_COLORS.length];
      const name = el('input');
      name.type = 'text';
      name.value = t.name;
      name.dataset.committed = t.name;
      name.size = 6;
      name.dataset.key = `${side}-${k}-term-${j}-name`;
      name.setAttribute('aria-label', `${v.name} term ${j + 1} name`);
      name.onchange = () => {
        const d = this.draft();
        d[side][k].terms[j].name = name.value;
        this.commit(d);
      };
      const type = el('select');
      for (const ty of types) type.append(opt(ty.name, ty.name));
      if (!types.some((ty) => ty.name === t.type)) type.append(opt(t.type, t.type));
      type.value = t.type;
      type.dataset.key = `${side}-${k}-term-${j}-type`;
      type.setAttribute('aria-label', `${v.name} term ${t.name} type`);
      type.onchange = () => {
        const d = this.draft();
        d[side][k].terms[j] = { name: t.name, type: type.value, params: this.retype(t, type.value, v) };
        this.commit(d);
      };
      const params = el('input');
      params.type = 'text';
      params.value = t.params.map(fmtParam).join(' ');
      params.dataset.committed = params.value;
      params.size = 15;
      params.dataset.key = `${side}-${k}-term-${j}-params`;
      params.dataset.testid = `fuzzy-params-${side}-${k}-${j}`;
      params.title = this.paramTitle(t);
      params.setAttribute('aria-label', `${v.name} term ${t.name} parameters (${this.paramTitle(t)})`);
      params.onchange = () => {
        const nums = params.value.trim().split(/[\s,;]+/).filter(Boolean).map(Number);
        const d = this.draft();
        d[side][k].terms[j].params = nums;
        this.commit(d);
      };
      const del = button('✕', '', `Remove term ${t.name} (rules that use it then use "any")`, () => this.removeTerm(side, k, j));
      del.className = 'small';
      del.setAttribute('aria-label', `Remove term ${t.name} of ${v.name}`);
      const cells = [sw, td(name), td(type), td(params), td(del)];
      tr.append(...cells);
      table.append(tr);
    });
    const add = button('+ term', `fuzzy-add-term-${side}-${k}`, `Add a term to ${v.name}`, () => this.addTerm(side, k));
    add.className = 'small';
    box.append(table, add);
    return box;
  }

  paramTitle(t) {
    const roles = this.types[t.type]?.roles ?? [];
    return roles.length ? `${t.type}: ${roles.join(', ')}` : t.type;
  }

  /** New parameters of `kind` placed where term `t` was: its unit shape mapped by role. */
  retype(t, kind, v) {
    const old = this.types[t.type];
    const pos = t.params.filter((_, i) => (old?.roles[i] ?? 'position') === 'position' || old?.roles[i] === 'value');
    let [a, b] = pos.length >= 2 ? [Math.min(...pos), Math.max(...pos)] : pos.length ? [pos[0] - 0.1 * (v.range[1] - v.range[0]), pos[0] + 0.1 * (v.range[1] - v.range[0])] : termSpan(v);
    if (!(b > a)) [a, b] = [a - 1, a + 1];
    return this.placed(kind, a, b);
  }

  placed(kind, a, b) {
    const ty = this.types[kind];
    if (kind === 'linear') return [...this.desc.inputs.map(() => 0), (a + b) / 2];
    const w = b - a;
    return ty.unit_params.map((x, i) => {
      switch (ty.roles[i]) {
        case 'width':
          return x * w;
        case 'slope':
          return x / w;
        case 'shape':
          return x;
        default:
          return a + x * w;
      }
    });
  }

  addTerm(side, k) {
    const d = this.draft();
    const v = d[side][k];
    const [lo, hi] = termSpan(v);
    const mid = (lo + hi) / 2;
    const w = (hi - lo) / 4;
    const kind = side === 'outputs' && d.type === 'sugeno' ? 'constant' : 'trimf';
    let n = v.terms.length + 1;
    while (v.terms.some((t) => t.name === `term${n}`)) n++;
    v.terms.push({ name: `term${n}`, type: kind, params: this.placed(kind, mid - w / 2, mid + w / 2) });
    this.commit(d);
  }

  /** Removes term j; rules that used it use "any" (or "none") there, later indices move down. */
  removeTerm(side, k, j) {
    const d = this.draft();
    d[side][k].terms.splice(j, 1);
    const part = side === 'inputs' ? 'antecedent' : 'consequent';
    for (const r of d.rules) {
      const ix = r[part][k];
      if (Math.abs(ix) === j + 1) r[part][k] = 0;
      else if (Math.abs(ix) > j + 1) r[part][k] = Math.sign(ix) * (Math.abs(ix) - 1);
    }
    this.commit(d);
  }

  ruleTable() {
    const s = this.desc;
    const rules = el('table', 'fz-rules');
    rules.dataset.testid = 'fuzzy-rules';
    const head = el('tr');
    head.append(el('th', '', '#'), el('th', '', 'strength'));
    for (const v of s.inputs) head.append(el('th', '', `if ${v.name}`));
    for (const v of s.outputs) head.append(el('th', '', `then ${v.name}`));
    head.append(el('th', '', 'weight'), el('th', '', 'join'), el('th', '', ''), el('th', '', 'rule (MATLAB verbose form)'));
    rules.append(head);
    const termSelect = (vars, j, ix, i, part, none) => {
      const sel = el('select');
      sel.append(opt(0, none));
      vars[j].terms.forEach((t, n) => sel.append(opt(n + 1, t.name)));
      vars[j].terms.forEach((t, n) => sel.append(opt(-(n + 1), `not ${t.name}`)));
      sel.value = ix;
      sel.dataset.key = `rule-${i}-${part}-${j}`;
      sel.dataset.testid = `fuzzy-rule-${i}-${part}-${j}`;
      sel.setAttribute('aria-label', `rule ${i + 1}: ${vars[j].name}`);
      sel.onchange = () => {
        const d = this.draft();
        d.rules[i][part][j] = Number(sel.value);
        this.commit(d);
      };
      return td(sel);
    };
    this.ruleRows = s.rules.map((r, i) => {
      const tr = el('tr');
      tr.dataset.rule = i;
      const bar = el('div', 'fz-bar-fill');
      const cell = el('td', 'fz-strength');
      const num = el('span');
      cell.append(bar, num);
      tr.append(el('td', '', String(i + 1)), cell);
      r.antecedent.forEach((ix, j) => tr.append(termSelect(s.inputs, j, ix, i, 'antecedent', 'any')));
      r.consequent.forEach((ix, j) => tr.append(termSelect(s.outputs, j, ix, i, 'consequent', 'none')));
      const w = numberField(r.weight, `rule-${i}-weight`, `rule ${i + 1} weight`);
      w.min = 0;
      w.max = 1;
      w.step = 0.05;
      w.className = 'fz-weight';
      w.onchange = () => {
        const d = this.draft();
        d.rules[i].weight = Number(w.value);
        this.commit(d);
      };
      const join = el('select');
      join.append(opt('and', 'and'), opt('or', 'or'));
      join.value = r.or ? 'or' : 'and';
      join.dataset.key = `rule-${i}-join`;
      join.setAttribute('aria-label', `rule ${i + 1}: and or or`);
      join.onchange = () => {
        const d = this.draft();
        d.rules[i].or = join.value === 'or';
        this.commit(d);
      };
      const dup = button('⧉', '', `Duplicate rule ${i + 1}`, () => {
        const d = this.draft();
        d.rules.splice(i + 1, 0, structuredClone(d.rules[i]));
        this.commit(d);
      });
      const del = button('✕', `fuzzy-rule-delete-${i}`, `Delete rule ${i + 1}`, () => {
        const d = this.draft();
        d.rules.splice(i, 1);
        this.commit(d);
      });
      dup.className = del.className = 'small';
      const acts = el('td', 'fz-rule-acts');
      acts.append(dup, del);
      const text = verbose(s, r, i);
      const t = el('td', 'fz-rule', text);
      t.title = text;
      tr.append(td(w), td(join), acts, t);
      rules.append(tr);
      return { tr, bar, num };
    });
    return rules;
  }

  surfaceBox() {
    const s = this.desc;
    const surf = el('div', 'fz-surface');
    const sx = el('select');
    const sy = el('select');
    const so = el('select');
    s.inputs.forEach((v, i) => {
      sx.append(opt(i, v.name));
      sy.append(opt(i, v.name));
    });
    s.outputs.forEach((v, i) => so.append(opt(i, v.name)));
    const keep = this.surfPick ?? { x: 0, y: s.inputs.length > 1 ? 1 : 0, out: 0 };
    sx.value = Math.min(keep.x, s.inputs.length - 1);
    sy.value = Math.min(keep.y, s.inputs.length - 1);
    so.value = Math.min(keep.out, s.outputs.length - 1);
    this.surfCanvas = el('canvas');
    this.surfCanvas.width = 240;
    this.surfCanvas.height = 240;
    this.surfCanvas.dataset.testid = 'fuzzy-surface';
    this.surfCanvas.setAttribute('aria-label', 'Control surface heat map');
    this.surfSel = { sx, sy, so };
    sx.onchange = sy.onchange = so.onchange = () => {
      this.surfPick = { x: Number(sx.value), y: Number(sy.value), out: Number(so.value) };
      this.drawSurface();
    };
    surf.append(el('div', 'fz-name', 'Control surface'), label('x', sx), label('y', sy), label('output', so), this.surfCanvas);
    this.surfLegend = el('div', 'fz-legend');
    surf.append(this.surfLegend);
    return surf;
  }

  /** A variable's name with the unit the pilot gives it. */
  nameOf(v) {
    const u = this.units[v.name];
    return u ? `${v.name} (${u})` : v.name;
  }

  async drawCurves(cv, v, output, k) {
    const n = 161;
    const [lo, hi] = this.spanOf(output ? 'outputs' : 'inputs', k);
    const { curves } = await this.bridge.request('fisCurves', { handle: 'panel', output, var: k, n, lo, hi });
    let before = null;
    const bv = this.before?.desc?.[output ? 'outputs' : 'inputs']?.[k];
    if (bv && bv.terms.length) before = (await this.bridge.request('fisCurves', { handle: 'before', output, var: k, n, lo, hi })).curves;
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
    // the system before a tuning, dashed grey beneath
    if (before) {
      c.strokeStyle = '#868e96';
      c.setLineDash([4, 3]);
      c.lineWidth = 1;
      for (let j = 0; j < before.length / n; j++) {
        c.beginPath();
        for (let i = 0; i < n; i++) {
          const mu = before[j * n + i];
          i ? c.lineTo(px(i), py(mu)) : c.moveTo(px(i), py(mu));
        }
        c.stroke();
      }
      c.setLineDash([]);
    }
    const terms = curves.length / n;
    for (let j = 0; j < terms; j++) {
      const t = v.terms[j];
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
      const name = t?.name ?? '';
      const w = c.measureText(name).width;
      const x = Math.max(L, Math.min(L + W - w, px(peak) - w / 2));
      c.fillText(name, x, j % 2 ? top + 10 : top - 3);
    }
    // the break points that can be dragged, as small squares on their term's curve
    const handles = [];
    if (this.valid) {
      v.terms.forEach((t, j) => {
        const roles = this.types[t.type]?.roles ?? [];
        t.params.forEach((p, i) => {
          if (roles[i] !== 'position' || p < lo || p > hi) return;
          const at = ((p - lo) / (hi - lo)) * (n - 1);
          const i0 = Math.max(0, Math.min(n - 2, Math.floor(at)));
          const mu = curves[j * n + i0] + (curves[j * n + i0 + 1] - curves[j * n + i0]) * (at - i0);
          handles.push({ term: j, param: i, x: L + ((p - lo) / (hi - lo)) * W, y: py(Number.isFinite(mu) ? mu : 0) });
        });
      });
      for (const h of handles) {
        c.fillStyle = TERM_COLORS[h.term % TERM_COLORS.length];
        c.fillRect(h.x - 3, h.y - 3, 6, 6);
      }
    }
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
    if (before) {
      c.fillStyle = '#868e96';
      c.fillText('dashed: before tuning', L + W - c.measureText('dashed: before tuning').width, top + 22);
    }
    cv._base = c.getImageData(0, 0, cv.width, cv.height);
    cv._plot = { L, W, lo, hi, top, H, handles };
    cv.title = `${this.nameOf(v)}: terms ${v.terms.map((t) => t.name).join(', ')}; drawn over ${lo_s} to ${hi_s} (range ${v.range.join(' to ')}); drag a square to move a break point`;
    cv.setAttribute('aria-label', cv.title);
  }

  /** Dragging a break point: the nearest square under the pointer moves along the axis, kept
   * between its term's neighbours where the type orders them; the axis holds still meanwhile. */
  dragHandles({ cv, side, k }) {
    const key = vkey(side, k);
    let drag = null;
    const toCanvas = (e) => {
      const r = cv.getBoundingClientRect();
      return [((e.clientX - r.left) * cv.width) / r.width, ((e.clientY - r.top) * cv.height) / r.height];
    };
    cv.onpointerdown = (e) => {
      const p = cv._plot;
      if (!p || !this.valid) return;
      const [x, y] = toCanvas(e);
      let best = null;
      for (const h of p.handles) {
        const d = Math.hypot(h.x - x, h.y - y);
        if (d < 9 && (!best || d < best.d)) best = { ...h, d };
      }
      if (!best) return;
      e.preventDefault();
      cv.setPointerCapture(e.pointerId);
      this.undo.push(JSON.stringify(this.desc));
      this.redo = [];
      this.frozen.set(key, [p.lo, p.hi]);
      drag = best;
    };
    cv.onpointermove = (e) => {
      if (!drag) return;
      const p = cv._plot;
      const [x] = toCanvas(e);
      const t = this.desc[side][k].terms[drag.term];
      let val = p.lo + ((x - p.L) / p.W) * (p.hi - p.lo);
      val = Math.max(p.lo, Math.min(p.hi, val));
      if (this.types[t.type]?.ordered) {
        const prev = t.params[drag.param - 1];
        const next = t.params[drag.param + 1];
        if (prev !== undefined) val = Math.max(prev, val);
        if (next !== undefined) val = Math.min(next, val);
      }
      t.params[drag.param] = Number(val.toPrecision(6));
      const field = this.root.querySelector(`[data-testid="fuzzy-params-${side}-${k}-${drag.term}"]`);
      if (field) field.value = field.dataset.committed = t.params.map(fmtParam).join(' ');
      this.check(false);
    };
    const end = () => {
      if (!drag) return;
      drag = null;
      this.frozen.delete(key);
      this.check(true);
    };
    cv.onpointerup = cv.onpointercancel = end;
  }

  markValue(cv, x) {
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
    if (!this.desc || !this.text) return;
    const n = this.desc.inputs.length;
    const x = this.desc.inputs.map((v, k) => this.x[k] ?? (v.range[0] + v.range[1]) / 2);
    const { y, firing } = await this.bridge.request('fisEval', { handle: 'panel', x: x.slice(0, n) });
    this.sliders.forEach(({ sl, val, cv, k }) => {
      sl.value = x[k];
      val.textContent = fmt(x[k]);
      this.markValue(cv, x[k]);
    });
    this.outVals.forEach(({ cv, val, k }) => {
      val.textContent = fmt(y[k]);
      this.markValue(cv, y[k]);
    });
    firing.forEach((f, i) => {
      const r = this.ruleRows?.[i];
      if (!r) return;
      r.bar.style.width = `${Math.round(f * 100)}%`;
      r.num.textContent = f > 0 ? fmt(f) : '';
      r.tr.classList.toggle('firing', f > 0);
      r.tr.dataset.strength = f;
    });
  }

  async drawSurface() {
    if (!this.surfSel || !this.text) return;
    const { sx: selX, sy: selY, so } = this.surfSel;
    const [ix, iy, out] = [Number(selX.value), Number(selY.value), Number(so.value)];
    const grid = 41;
    const xs = this.desc.inputs;
    const [sx, sy] = [this.spanOf('inputs', ix), this.spanOf('inputs', iy)];
    const base = xs.map((v, k) => this.x[k] ?? (v.range[0] + v.range[1]) / 2);
    const { z } = await this.bridge.request('fisSurface', { handle: 'panel', ix, iy, out, grid, base, span: [...sx, ...sy] });
    const c = this.surfCanvas.getContext('2d');
    const [lo, hi] = this.desc.outputs[out].range;
    const cell = this.surfCanvas.width / grid;
    for (let j = 0; j < grid; j++)
      for (let i = 0; i < grid; i++) {
        const t = (z[j * grid + i] - lo) / (hi - lo);
        c.fillStyle = heat(t);
        c.fillRect(i * cell, this.surfCanvas.height - (j + 1) * cell, cell + 1, cell + 1);
      }
    this.surface = z;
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

/** A variable's key: in0, out1 ('in' or 'inputs', else an output). */
function vkey(side, k) {
  return `${side === 'in' || side === 'inputs' ? 'in' : 'out'}${k}`;
}

function heat(t) {
  t = Math.max(0, Math.min(1, t));
  const r = Math.round(255 * Math.min(1, 2 * t));
  const b = Math.round(255 * Math.min(1, 2 * (1 - t)));
  const g = Math.round(255 * (1 - Math.abs(2 * t - 1)) * 0.85);
  return `rgb(${r},${g},${b})`;
}
/** A parameter as it is typed back: the shortest text that reads as the same number. */
function fmtParam(v) {
  return String(v);
}

/** A rule as MATLAB's showrule writes it (verbose): "If (E1 is Z) and (E2 is not N) then (S is L) (1)". */
function verbose(s, r, i) {
  const part = (vars, ix, j) => `(${vars[j].name} is ${ix < 0 ? 'not ' : ''}${vars[j].terms[Math.abs(ix) - 1]?.name ?? '?'})`;
  const ifs = r.antecedent.map((ix, j) => (ix === 0 ? null : part(s.inputs, ix, j))).filter(Boolean).join(r.or ? ' or ' : ' and ');
  const thens = r.consequent.map((ix, j) => (ix === 0 ? null : part(s.outputs, ix, j))).filter(Boolean).join(', ');
  return `${i + 1}. If ${ifs} then ${thens} (${fmt(r.weight)})`;
}
function numberField(value, key, aria) {
  const f = el('input');
  f.type = 'number';
  f.step = 'any';
  f.value = String(value);
  f.dataset.committed = f.value;
  f.dataset.key = key;
  f.className = 'fz-num';
  f.setAttribute('aria-label', aria);
  return f;
}
