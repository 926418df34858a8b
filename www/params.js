// The parameter forms, rendered from the core's scenario schema (`handsim schema`, which the
// worker hands over at boot): groups, labels, units, defaults, ranges and options all come
// from it. Values are written into the scenario object; nothing is sent to the worker while a
// field is invalid.

let SCHEMA = {};

/** The schema object of the core (dotted key -> {type, unit, label, group, default, ...}). */
export function setSchema(schema) {
  SCHEMA = schema;
}
export function schemaKey(key) {
  return SCHEMA[key];
}
export function schemaAll() {
  return SCHEMA;
}

// groups shown folded until opened (the rest are open)
const FOLDED = new Set(['Solver', 'Limits']);
// the form edits these kinds of keys; lists and objects have their own editors (the track)
const EDITABLE = new Set(['number', 'integer', 'boolean', 'choice', 'preset']);

export function getPath(obj, key) {
  return key.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
}
export function setPath(obj, key, value) {
  const parts = key.split('.');
  let cur = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    if (typeof cur[parts[i]] !== 'object' || cur[parts[i]] === null) cur[parts[i]] = {};
    cur = cur[parts[i]];
  }
  if (value === undefined) delete cur[parts[parts.length - 1]];
  else cur[parts[parts.length - 1]] = value;
}

/** Whether a key's `when` conditions hold in the scenario (a condition key left out takes its
 * default), and the switch objects it sits in are switched on. */
export function applies(k, s, key) {
  const when = Object.entries(k.when ?? {}).every(([p, vs]) => {
    const v = getPath(s, p) ?? SCHEMA[p]?.default;
    return vs.includes(v);
  });
  if (!when || key === undefined) return when;
  const parts = key.split('.');
  for (let i = 1; i < parts.length; i++) {
    const parent = parts.slice(0, i).join('.');
    if (SCHEMA[parent]?.switch && getPath(s, parent) === undefined) return false;
  }
  return true;
}

function rangeText(k) {
  const lo = k.min === undefined ? '' : `${k.min_exclusive ? '>' : '≥'} ${k.min}`;
  const hi = k.max === undefined ? '' : `≤ ${k.max}`;
  return [lo, hi].filter(Boolean).join(', ');
}

/** The problem with a number field's text, or null. Only a dot is a decimal mark. */
export function validateNumber(k, raw) {
  const text = String(raw ?? '').trim();
  if (text === '') return k.required === true ? 'is required' : null;
  if (/^[+-]?\d+,\d+$/.test(text)) return `uses a comma: write ${text.replace(',', '.')}`;
  const v = Number(text);
  if (!Number.isFinite(v)) return 'must be a number';
  if (k.type === 'integer' && !Number.isInteger(v)) return 'must be a whole number';
  if (k.min !== undefined && (k.min_exclusive ? v <= k.min : v < k.min)) return `must be ${k.min_exclusive ? '>' : '≥'} ${k.min}`;
  if (k.max !== undefined && v > k.max) return `must be ≤ ${k.max}`;
  return null;
}

/** The form's choices of a key as [value, label] (values as strings). */
function choices(k) {
  const opts = (k.options ?? []).map((o) => [String(o.value), o.label]);
  if (k.type === 'boolean') return [['', `default (${k.default_from})`], ['true', 'on'], ['false', 'off']];
  if (k.default === null && k.required !== true && k.required !== '4dof') {
    return [['', k.default_from ? `default (${k.default_from})` : '—'], ...opts];
  }
  return opts;
}

function fieldFor(k, cur) {
  let input;
  if (k.switch) {
    // on: the object is there (its required keys filled in); off: it is left out
    input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = cur !== undefined;
  } else if (k.type === 'boolean' && k.default !== null) {
    input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = cur === undefined ? !!k.default : !!cur;
  } else if (k.type === 'boolean' || k.type === 'choice' || k.type === 'preset') {
    input = document.createElement('select');
    for (const [v, t] of choices(k)) {
      const o = document.createElement('option');
      o.value = v;
      o.textContent = t;
      input.append(o);
    }
    if (k.type === 'preset' && cur !== undefined && typeof cur !== 'string') {
      // an inline table or system (from a file): kept as it is unless another is picked
      const o = document.createElement('option');
      o.value = '__inline__';
      o.textContent = 'loaded from a file';
      input.prepend(o);
      input.value = '__inline__';
    } else if (k.type === 'preset' && typeof cur === 'string' && /\[System\]|^\s*Engine:|FUNCTION_BLOCK/.test(cur)) {
      const o = document.createElement('option');
      o.value = '__inline__';
      o.textContent = 'edited or loaded (.fis text)';
      input.prepend(o);
      input.value = '__inline__';
    } else {
      input.value = cur === undefined ? String(k.default ?? '') : String(cur);
    }
  } else {
    input = document.createElement('input');
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.value = cur === undefined ? '' : String(cur);
    if (cur === undefined && k.default !== null) input.placeholder = String(k.default);
    else if (cur === undefined && k.default_from) input.placeholder = `from ${k.default_from}`;
    const r = rangeText(k);
    input.title = `${r}${k.default !== null ? `${r ? '; ' : ''}default ${k.default}` : ''}`;
  }
  return input;
}

/** The value a field's input holds, for the scenario (undefined: leave the key out). */
function valueOf(k, input) {
  if (k.switch) return input.checked ? {} : undefined;
  if (input.type === 'checkbox') return input.checked;
  const v = input.value;
  if (v === '' || v === '__inline__') return undefined;
  if (k.type === 'number' || k.type === 'integer') return Number(v.trim());
  if (k.type === 'boolean') return v === 'true';
  if (k.type === 'choice' && (k.options ?? []).some((o) => typeof o.value === 'number')) return Number(v);
  return v;
}

/** The range a number's slider spans: the schema's bounds, or where a bound is missing, out
 * to twice the larger of the value and the default (at least 1). */
export function sliderRange(k, value) {
  const ref = Math.max(Math.abs(Number(value) || 0), Math.abs(Number(k.default) || 0), 1);
  let lo = k.min ?? (k.max !== undefined && k.max <= 0 ? -2 * ref : 0);
  let hi = k.max ?? 2 * ref + (k.min !== undefined && k.min > 0 ? k.min : 0);
  if (k.max === undefined && k.min !== undefined && k.min < 0) lo = Math.max(k.min, -2 * ref);
  if (hi - lo > 1e6) hi = lo + 2 * ref;
  const span = hi - lo;
  // a power of ten, some 400 steps or more over the range (a slider snaps to min + k·step)
  const step = k.type === 'integer' ? Math.max(1, 10 ** Math.floor(Math.log10(span / 400))) : 10 ** Math.floor(Math.log10(span / 400));
  if (k.min_exclusive) lo += step;
  return { lo, hi, step };
}

/** Renders the forms for `scenario` into `root`; onChange(scenario, errors, key) after each edit,
 * onLive(key, value) while a slider moves (the value not yet committed). */
export function renderParams(root, scenario, onChange, onLive = () => {}) {
  root.replaceChildren();
  const errors = new Map();
  const groups = new Map();
  for (const [key, k] of Object.entries(SCHEMA)) {
    if (!(EDITABLE.has(k.type) || k.switch) || key.includes('[') || key === 'vehicle') continue;
    if (!applies(k, scenario, key)) continue;
    if (!groups.has(k.group)) groups.set(k.group, []);
    groups.get(k.group).push([key, k]);
  }
  for (const [title, keys] of groups) {
    const fs = document.createElement('details');
    fs.className = 'param-group';
    fs.open = !FOLDED.has(title);
    const lg = document.createElement('summary');
    lg.textContent = title;
    fs.append(lg);
    for (const [key, k] of keys) {
      const id = 'p-' + key.replace(/\./g, '-');
      const row = document.createElement('div');
      row.className = 'param';
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = k.label;
      label.title = `${k.description} (${key})`;
      const input = fieldFor(k, getPath(scenario, key));
      input.id = id;
      input.dataset.key = key;
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = k.unit === '-' ? '' : k.unit;
      const err = document.createElement('div');
      err.className = 'field-error';
      err.setAttribute('role', 'alert');
      const isNum = k.type === 'number' || k.type === 'integer';
      // validates the field's text and shows the message (or clears it); returns the message
      const check = () => {
        const msg = isNum ? validateNumber(k, input.value) : null;
        err.textContent = msg ? `${k.label} ${msg}` : '';
        input.setAttribute('aria-invalid', msg ? 'true' : 'false');
        return msg;
      };
      const commit = () => {
        const msg = check();
        if (msg) {
          errors.set(key, `${k.label} ${msg}`);
          onChange(null, [...errors.values()], key);
          return;
        }
        errors.delete(key);
        if (input.value === '__inline__') return;
        setPath(scenario, key, valueOf(k, input));
        if (k.switch && input.checked) fillRequired(scenario, key + '.');
        fixup(scenario, key);
        onChange(scenario, [...errors.values()], key);
      };
      input.addEventListener('change', commit);
      // a value that came from a file or a link is checked as it is shown (the core checks it
      // again when it runs, and the page shows its message too)
      if (isNum && input.value !== '') check();
      if (isNum) input.addEventListener('input', check);
      row.append(label, input, unit);
      if (isNum) {
        // a slider over the schema's range: the car re-drives live while it moves, and the
        // value is committed (a new run) on release
        const cur = input.value !== '' ? Number(input.value) : k.default ?? k.suggested ?? 0;
        const { lo, hi, step } = sliderRange(k, cur);
        const slider = document.createElement('input');
        slider.type = 'range';
        slider.className = 'slider';
        slider.min = String(lo);
        slider.max = String(hi);
        slider.step = String(step);
        slider.value = String(Number.isFinite(cur) ? cur : lo);
        slider.dataset.sliderFor = key;
        slider.setAttribute('aria-label', `${k.label} (${k.unit || 'value'}), slider`);
        slider.addEventListener('input', () => {
          input.value = slider.value;
          check();
          onLive(key, Number(slider.value));
        });
        slider.addEventListener('change', () => {
          input.value = slider.value;
          commit();
        });
        input.addEventListener('change', () => {
          if (input.value !== '' && Number.isFinite(Number(input.value))) slider.value = input.value;
        });
        row.append(slider);
      }
      row.append(err);
      fs.append(row);
    }
    root.append(fs);
  }
}

/** Required keys that apply to the scenario and are missing, filled with the schema's starting values. */
function fillRequired(s, prefix) {
  for (const [key, k] of Object.entries(SCHEMA)) {
    if (!key.startsWith(prefix) || key.includes('[') || k.required !== true || !applies(k, s)) continue;
    if (getPath(s, key) !== undefined) continue;
    if (k.suggested !== undefined) setPath(s, key, k.suggested);
    else if (k.type === 'preset' && k.options?.length) setPath(s, key, k.options[0].value);
    else if (k.type === 'object') setPath(s, key, {});
  }
}

/** Keeps the scenario consistent after a structural edit (e.g. a new manoeuvre kind). */
function fixup(s, key) {
  if (key === 'manoeuvre.kind') {
    const kind = s.manoeuvre.kind;
    const points = s.manoeuvre.points_m;
    s.manoeuvre = { kind };
    // a path keeps its targets; a new one starts with a gentle slalom
    if (kind === 'path') s.manoeuvre.points_m = points ?? [[0, 0], [30, 5], [60, 0], [90, 5]];
    else delete s.driver;
    fillRequired(s, 'manoeuvre.');
  }
  if (key === 'vehicle.tyre.kind') {
    const t = s.vehicle.tyre;
    s.vehicle.tyre = { kind: t.kind };
    for (const c of ['camber_stiffness_front_n_per_rad', 'camber_stiffness_rear_n_per_rad']) if (t[c] !== undefined) s.vehicle.tyre[c] = t[c];
    fillRequired(s, 'vehicle.tyre.');
  }
  if ((key === 'model' || key === 'driver.kind') && s.driver) {
    // keys that do not apply any more are refused by the core: the driver's 4dof keys (speed
    // and yaw control) with the 2dof model, a law's own keys with another law
    for (const [k2, k] of Object.entries(SCHEMA)) if (k2.startsWith('driver.') && !applies(k, s)) setPath(s, k2, undefined);
  }
  if (s.driver && Object.keys(s.driver).length === 0) delete s.driver;
}
