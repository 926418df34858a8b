// Tuning the Fuzzy panel's system in the page, as `handsim tune` does in the CLI: the search
// (the core's differential evolution or CMA-ES, a tune::Search) lives in the first worker, which hands
// out each generation's systems; every worker of the page costs its share by driving the
// scenario at each chosen speed. Progress, the best cost and the best run are shown as it goes;
// Stop keeps the best found, and the same seed gives the same result.
import { el, label, button, fmt, opt } from './dom.js';

export class TunePanel {
  constructor(panel) {
    this.panel = panel;
    this.root = el('details', 'fz-tune');
    this.root.dataset.testid = 'fuzzy-tune-box';
    const sum = el('summary', '', 'Tune this system');
    sum.title = 'Search the membership functions (and optionally the rule weights and output gain) for the lowest closed-loop cost on the scenario';
    const form = el('div', 'fz-bar');
    this.speeds = field('text', '', 'fuzzy-tune-speeds', 'Speeds (km/h) the scenario is driven at, separated by commas; empty: the scenario\'s own');
    this.speeds.size = 14;
    this.speeds.placeholder = "the scenario's";
    this.budget = field('number', '300', 'fuzzy-tune-budget', 'Cost evaluations at most');
    this.budget.min = 1;
    this.budget.step = 1;
    this.seed = field('number', '1', 'fuzzy-tune-seed', 'The random seed: the same seed gives the same result');
    this.seed.min = 0;
    this.seed.step = 1;
    const to = panel.tuneOptions; // the core's searches and cost defaults
    this.method = el('select');
    this.method.dataset.testid = 'fuzzy-tune-method';
    this.method.title = 'The search: differential evolution explores widely, CMA-ES adapts its steps to the cost';
    for (const m of to.methods) this.method.append(opt(m.value, m.label));
    this.penalty = field('number', String(to.miss_penalty_s_per_m), 'fuzzy-tune-penalty', 'Seconds added to the cost per metre of each miss beyond the hit radius');
    this.penalty.min = 0;
    this.penalty.step = 'any';
    this.penalty.size = 5;
    this.mfs = check(true, 'fuzzy-tune-mfs');
    this.weights = check(false, 'fuzzy-tune-weights');
    this.gain = check(false, 'fuzzy-tune-gain');
    this.start = button('Tune', 'fuzzy-tune', 'Start tuning on all of the page\'s workers', () => this.run());
    this.start.className = 'primary';
    this.stopBtn = button('Stop', 'fuzzy-tune-stop', 'Stop after the current generation and keep the best found', () => (this.stopping = true));
    this.stopBtn.disabled = true;
    form.append(
      label('speeds (km/h)', this.speeds),
      label('budget', this.budget),
      label('seed', this.seed),
      label('search', this.method),
      label('miss penalty (s/m)', this.penalty),
      labelled(this.mfs, 'membership functions'),
      labelled(this.weights, 'rule weights'),
      labelled(this.gain, 'output gain'),
      this.start,
      this.stopBtn,
    );
    this.unfinished = to.unfinished_penalty_s;
    const cost = el('p', 'unit');
    const costText = () => (cost.textContent = `Cost per scenario: the time to complete, plus ${this.penalty.value || 0} s per metre of each miss beyond the hit radius, plus ${this.unfinished} s if the car loses control or does not finish.`);
    costText();
    this.penalty.addEventListener('input', costText);
    this.bar = el('progress');
    this.bar.max = 1;
    this.bar.value = 0;
    this.bar.hidden = true;
    this.status = el('span', 'fz-tune-status');
    this.status.dataset.testid = 'fuzzy-tune-status';
    this.status.setAttribute('role', 'status');
    this.openBtn = button('Open the result in the editor', 'fuzzy-tune-open', 'Make the best system found the one being edited (undoable), with the system before drawn dashed', () => this.open());
    this.openBtn.hidden = true;
    const prog = el('div', 'fz-bar');
    prog.append(this.bar, this.status, this.openBtn);
    this.root.append(sum, form, cost, prog);
  }

  enable(ok) {
    if (!this.running) this.start.disabled = !ok;
  }

  speedList() {
    const t = this.speeds.value.trim();
    if (!t) return [];
    const v = t.split(/[\s,;]+/).filter(Boolean).map(Number);
    if (v.some((x) => !(x > 0))) throw new Error(`speeds must be positive numbers in km/h, separated by commas; got "${t}"`);
    return v;
  }

  async run() {
    const host = this.panel.host;
    if (!this.panel.valid || this.running) return;
    let speeds;
    try {
      speeds = this.speedList();
    } catch (e) {
      this.status.textContent = e.message;
      return;
    }
    const scenario = JSON.stringify(host.scenario());
    const options = {
      budget: Math.max(1, Math.round(Number(this.budget.value) || 1)),
      seed: Math.max(0, Math.round(Number(this.seed.value) || 0)),
      membership_functions: this.mfs.checked,
      rule_weights: this.weights.checked,
      output_scale: this.gain.checked,
      method: this.method.value,
    };
    const missPenalty = Number(this.penalty.value);
    if (!(missPenalty >= 0) || this.penalty.value.trim() === '') {
      this.status.textContent = `the miss penalty must be a number of seconds per metre >= 0, got "${this.penalty.value}"`;
      return;
    }
    const workers = host.workers();
    const leader = workers[0];
    this.startDesc = structuredClone(this.panel.desc);
    this.running = true;
    this.stopping = false;
    this.result = null;
    this.start.disabled = true;
    this.stopBtn.disabled = false;
    this.openBtn.hidden = true;
    this.bar.hidden = false;
    this.bar.value = 0;
    const t0 = performance.now();
    try {
      const { dim } = await leader.request('tuneStart', { fis: this.panel.text, scenario, speeds, options });
      this.status.textContent = `tuning ${dim} numbers on ${workers.length} worker${workers.length === 1 ? '' : 's'}…`;
      let best = Infinity;
      let r = null;
      for (;;) {
        const { systems } = await leader.request('tuneAsk', {});
        if (!systems.length) break;
        const costs = await this.costAll(workers, { scenario, speeds, missPenalty }, systems, r?.evaluations ?? 0, options.budget);
        r = await leader.request('tuneTell', { costs });
        this.bar.value = r.evaluations / options.budget;
        this.status.textContent = `${r.evaluations} of ${options.budget} evaluations · best cost ${fmt(r.best_cost)} s (start ${fmt(r.cost_start)} s) · ${((performance.now() - t0) / 1000).toFixed(1)} s`;
        if (r.best_cost < best) {
          best = r.best_cost;
          await host.showBest?.(r.best);
        }
        if (this.stopping) break;
      }
      this.result = { ...r, seconds: (performance.now() - t0) / 1000, stopped: this.stopping, options, speeds, missPenalty };
      this.status.textContent = `${this.stopping ? 'stopped' : 'done'}: ${r.evaluations} evaluations, best cost ${fmt(r.best_cost)} s against ${fmt(r.cost_start)} s at the start (seed ${options.seed}, ${this.result.seconds.toFixed(1)} s)`;
      this.openBtn.hidden = false;
    } catch (e) {
      this.status.textContent = `tuning failed: ${e.message ?? e}`;
    } finally {
      this.running = false;
      this.start.disabled = !this.panel.valid;
      this.stopBtn.disabled = true;
      this.bar.hidden = true;
    }
  }

  /** The costs of a generation, its systems shared out over the workers in order. */
  async costAll(workers, job, systems, doneBefore, budget) {
    const k = Math.min(workers.length, systems.length);
    const parts = Array.from({ length: k }, (_, w) => systems.filter((_, i) => i % k === w));
    const done = new Array(k).fill(0);
    const replies = await Promise.all(
      parts.map((part, w) =>
        workers[w].request('tuneCost', { ...job, systems: part }, {
          onProgress: (p) => {
            done[w] = p * part.length;
            this.bar.value = (doneBefore + done.reduce((a, c) => a + c, 0)) / budget;
          },
        }),
      ),
    );
    return systems.map((_, i) => replies[i % k].costs[Math.floor(i / k)]);
  }

  async open() {
    if (!this.result?.best) return;
    await this.panel.openTuned(this.result.best, this.startDesc);
  }
}

function field(type, value, testid, title) {
  const f = el('input');
  f.type = type;
  f.value = value;
  f.dataset.testid = testid;
  f.dataset.committed = value;
  f.title = title;
  return f;
}
function check(on, testid) {
  const b = el('input');
  b.type = 'checkbox';
  b.checked = on;
  b.dataset.testid = testid;
  return b;
}
function labelled(box, text) {
  const l = el('label');
  l.append(box, document.createTextNode(` ${text}`));
  return l;
}
