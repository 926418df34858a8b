// The simulation worker: a thin layer over the wasm core. One message in per request
// ({id, type, ...}), one message out ({id, ok, ...}); result columns are transferred.
import init, * as core from '../handsim.js';

let ready = null;
let wasmMemory = null; // the core's linear memory (for the memory figure of the benchmark)
const fuzzy = new Map(); // handle -> FuzzySystem
let tuner = null; // the tuning this worker leads (core.Tuner), if any

async function boot() {
  wasmMemory = (await init()).memory;
  return core;
}

function columnsOut(res) {
  const columns = res.columns; // Array of Float64Array (JS-owned copies)
  return { names: res.names, columns, summary: res.summary, transfer: columns.map((c) => c.buffer) };
}

const handlers = {
  async run(msg) {
    const t0 = performance.now();
    // a live re-run (a target or a slider moving) keeps the channels that draw the path alone
    const res = msg.path ? core.run_scenario_path(msg.scenario) : core.run_scenario(msg.scenario);
    const out = columnsOut(res);
    // time in the worker: parse + run + columns out of wasm (the benchmark's breakdown)
    const workerMs = performance.now() - t0;
    return [{ names: out.names, columns: out.columns, summary: out.summary, worker_ms: workerMs }, out.transfer];
  },
  // the scenario with each driver (the core swaps the law as handsim compare does); progress
  // after each run, every run's columns transferred in the one reply
  async compare(msg) {
    const runs = [];
    const transfer = [];
    for (let i = 0; i < msg.kinds.length; i++) {
      const kind = msg.kinds[i];
      let scenario, res;
      try {
        scenario = core.scenario_for_driver(msg.scenario, kind);
        res = core.run_scenario(scenario);
      } catch (e) {
        throw new Error(`${kind}: ${e.message ?? e}`);
      }
      const out = columnsOut(res);
      runs.push({ kind, scenario, names: out.names, columns: out.columns, summary: out.summary });
      transfer.push(...out.transfer);
      self.postMessage({ id: msg.id, progress: (i + 1) / msg.kinds.length });
    }
    return [{ runs }, transfer];
  },
  // a standard handling test: the core's outcome and the plotted channels of its runs
  async handlingTest(msg) {
    const res = core.handling_test(msg.name, msg.scenario, JSON.stringify(msg.params ?? {}));
    const transfer = res.runs.flatMap((r) => r.columns.map((c) => c.buffer));
    return [{ outcome: res.outcome, runs: res.runs.map((r) => ({ label: r.label, names: r.names, columns: r.columns })) }, transfer];
  },
  async validate(msg) {
    return [{ error: core.validate_scenario(msg.scenario) ?? null }, []];
  },
  async sweep(msg) {
    // one summary per value; progress after each run
    const rows = [];
    for (let i = 0; i < msg.values.length; i++) {
      let summary = null;
      let err = null;
      try {
        // the core sets the key (and a path's time limit for a speed sweep), as handsim sweep
        summary = core.sweep_point_summary(msg.scenario, msg.key, msg.values[i]);
      } catch (e) {
        err = String(e.message ?? e);
      }
      rows.push({ value: msg.values[i], summary, error: err });
      self.postMessage({ id: msg.id, progress: (i + 1) / msg.values.length });
    }
    return [{ rows }, []];
  },
  async presets(msg) {
    const kinds = ['scenarios', 'vehicles', 'tyres', 'fis'];
    const out = {};
    for (const k of kinds) {
      out[k] = {};
      for (const n of core.preset_names(k)) out[k][n] = core.preset(k, n);
    }
    // and what the core knows of its formats: the page renders its forms and plots from them
    return [{ presets: out, schema: JSON.parse(core.scenario_schema()), channels: JSON.parse(core.channel_table()), pilotVariables: JSON.parse(core.pilot_variables()), tests: JSON.parse(core.handling_tests()), fisOptions: JSON.parse(core.fis_options()), tuneOptions: JSON.parse(core.tune_options()) }, []];
  },
  // benchmark: ns per 4DOF right-hand-side evaluation, timed in the core
  async benchRhs(msg) {
    return [{ ns: core.bench_rhs_4dof(msg.n ?? 200000) }, []];
  },
  // bytes of the core's linear memory (it grows and never shrinks: the high-water mark)
  async memory() {
    return [{ wasm_bytes: wasmMemory.buffer.byteLength }, []];
  },
  async fisDescribe(msg) {
    return [{ description: JSON.parse(core.fis_describe(msg.text)) }, []];
  },
  async fisConvert(msg) {
    return [{ text: core.fis_convert(msg.text, msg.to) }, []];
  },
  // an edited system checked as handsim fis check checks a file: {ok, problems, text, system}
  async fisEdit(msg) {
    return [{ result: JSON.parse(core.fis_edit(JSON.stringify(msg.system))) }, []];
  },
  // a tuning: this worker holds the search; any worker costs a generation's systems
  async tuneStart(msg) {
    tuner?.free();
    tuner = null;
    tuner = new core.Tuner(msg.fis, msg.scenario, Float64Array.from(msg.speeds), JSON.stringify(msg.options));
    return [{ dim: tuner.dim() }, []];
  },
  async tuneAsk() {
    if (!tuner) throw new Error('no tuning started');
    return [{ systems: tuner.ask() }, []];
  },
  async tuneTell(msg) {
    if (!tuner) throw new Error('no tuning started');
    tuner.tell(Float64Array.from(msg.costs));
    return [{ evaluations: tuner.evaluations(), best_cost: tuner.best_cost(), cost_start: tuner.cost_start(), best: tuner.best_text() }, []];
  },
  async tuneCost(msg) {
    const costs = [];
    for (let i = 0; i < msg.systems.length; i++) {
      costs.push(core.tune_cost(msg.scenario, Float64Array.from(msg.speeds), msg.systems[i], msg.missPenalty));
      self.postMessage({ id: msg.id, progress: (i + 1) / msg.systems.length });
    }
    return [{ costs }, []];
  },
  async fisLoad(msg) {
    const sys = new core.FuzzySystem(msg.text, msg.points ?? 101);
    fuzzy.get(msg.handle)?.free();
    fuzzy.set(msg.handle, sys);
    return [{ loaded: true }, []];
  },
  async fisEval(msg) {
    const sys = fuzzy.get(msg.handle);
    if (!sys) throw new Error('no fuzzy system loaded');
    const y = sys.eval(Float64Array.from(msg.x));
    const firing = sys.firing();
    const agg = msg.aggregated ? Array.from({ length: y.length }, (_, j) => sys.aggregated(j)) : [];
    return [{ y, firing, aggregated: agg }, []];
  },
  // many input rows in one message (rows of one value per input, flat); `repeat` > 1 repeats
  // the batch and reports the time per batch measured here in the worker (the benchmark)
  async fisEvalBatch(msg) {
    const sys = fuzzy.get(msg.handle);
    if (!sys) throw new Error('no fuzzy system loaded');
    const x = Float64Array.from(msg.x);
    const repeat = Math.max(1, msg.repeat ?? 1);
    const t0 = performance.now();
    let y = sys.eval_batch(x);
    for (let r = 1; r < repeat; r++) y = sys.eval_batch(x);
    const ms = (performance.now() - t0) / repeat;
    return [{ y, ms_per_batch: ms }, [y.buffer]];
  },
  async fisCurves(msg) {
    const sys = fuzzy.get(msg.handle);
    if (!sys) throw new Error('no fuzzy system loaded');
    const c = sys.term_curves(msg.output, msg.var, msg.n, msg.lo, msg.hi);
    return [{ curves: c }, [c.buffer]];
  },
  async fisSurface(msg) {
    const sys = fuzzy.get(msg.handle);
    if (!sys) throw new Error('no fuzzy system loaded');
    const z = sys.surface(msg.ix, msg.iy, msg.out, msg.grid, Float64Array.from(msg.base), Float64Array.from(msg.span));
    return [{ z }, [z.buffer]];
  },
};


self.onmessage = async (ev) => {
  const msg = ev.data;
  try {
    if (!ready) ready = boot();
    await ready;
    if (msg.type === 'hello') {
      self.postMessage({ id: msg.id, ok: true, ready: true });
      return;
    }
    const h = handlers[msg.type];
    if (!h) throw new Error(`unknown request type ${msg.type}`);
    const [payload, transfer] = await h(msg);
    self.postMessage({ id: msg.id, ok: true, ...payload }, transfer);
  } catch (e) {
    self.postMessage({ id: msg.id, ok: false, error: String(e?.message ?? e) });
  }
};
