// One worker bridge for the page (squoosh style): requests carry ids and resolve promises.
// Policy: a new `run` supersedes a queued one (only the latest edit matters); a running
// request is never interrupted (runs take milliseconds); other requests queue in order.
// A crashed worker is reported through onStatus and restarted; pending requests fail.

export class SimBridge {
  constructor({ url = new URL('./worker.js', import.meta.url), onStatus = () => {} } = {}) {
    this.url = url;
    this.onStatus = onStatus;
    this.nextId = 1;
    this.pending = new Map();
    this.queue = [];
    this.busy = false;
    this.crashes = 0;
    this.start();
  }

  start() {
    this.worker = new Worker(this.url, { type: 'module' });
    this.worker.onmessage = (ev) => this.onMessage(ev.data);
    this.worker.onerror = (ev) => this.onCrash(ev.message || 'worker failed to load');
    this.worker.onmessageerror = () => this.onCrash('worker sent a message that could not be read');
    this.ready = this.request('hello', {}, { front: true });
  }

  onCrash(message) {
    this.crashes += 1;
    const err = new Error(`simulation worker crashed: ${message}`);
    for (const p of this.pending.values()) p.reject(err);
    for (const q of this.queue) q.reject(err);
    this.pending.clear();
    this.queue = [];
    this.busy = false;
    this.worker.terminate();
    this.onStatus({ kind: 'crash', message: err.message });
    if (this.crashes <= 3) {
      this.start();
      this.ready.then(() => this.onStatus({ kind: 'restarted' }));
    }
  }

  onMessage(msg) {
    const p = this.pending.get(msg.id);
    if (!p) return;
    if (msg.progress !== undefined && msg.ok === undefined) {
      p.onProgress?.(msg.progress);
      return;
    }
    this.pending.delete(msg.id);
    this.busy = false;
    if (msg.ok) p.resolve(msg);
    else p.reject(new Error(msg.error));
    this.pump();
  }

  request(type, payload, { onProgress, front = false } = {}) {
    return new Promise((resolve, reject) => {
      const job = { type, payload, resolve, reject, onProgress };
      if (type === 'run') {
        // supersede a queued (not yet started) run
        const i = this.queue.findIndex((q) => q.type === 'run');
        if (i >= 0) {
          this.queue[i].reject(Object.assign(new Error('superseded by a newer run'), { superseded: true }));
          this.queue.splice(i, 1);
        }
      }
      if (front) this.queue.unshift(job);
      else this.queue.push(job);
      this.pump();
    });
  }

  pump() {
    if (this.busy || this.queue.length === 0) return;
    const job = this.queue.shift();
    const id = this.nextId++;
    this.pending.set(id, job);
    this.busy = true;
    this.worker.postMessage({ id, type: job.type, ...job.payload });
  }

  /** A run; `path: true` keeps only the channels that draw the path (a live re-run). */
  run(scenario, { path = false } = {}) {
    return this.request('run', { scenario: typeof scenario === 'string' ? scenario : JSON.stringify(scenario), path });
  }
}
