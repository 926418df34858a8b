// The parameter forms: grouped as a vehicle engineer would, with units, defaults, allowed
// ranges and an inline error on bad values. Values are written into the scenario object;
// nothing is sent to the worker while a field is invalid.

const num = (key, label, unit, min, max, { def, step = 'any', minExclusive = false, when } = {}) => ({ type: 'number', key, label, unit, min, max, def, step, minExclusive, when });
const sel = (key, label, options, { def, when } = {}) => ({ type: 'select', key, label, options, def, when });
const chk = (key, label, { def = false, when } = {}) => ({ type: 'checkbox', key, label, def, when });

const isPath = (s) => s.manoeuvre?.kind === 'path';
const is4 = (s) => s.model === '4dof';
const mk = (...kinds) => (s) => kinds.includes(s.manoeuvre?.kind);

export const GROUPS = [
  {
    title: 'Run',
    fields: [
      sel('model', 'Model', [['2dof', '2DOF bicycle'], ['4dof', '4DOF with roll']]),
      num('speed_kmh', 'Speed', 'km/h', 1, 400),
      num('duration_s', 'Time limit', 's', 0, 3600, { minExclusive: true }),
      num('output_dt_s', 'Output step', 's', 0.0001, 1, { def: 0.01 }),
    ],
  },
  {
    title: 'Manoeuvre',
    fields: [
      sel('manoeuvre.kind', 'Kind', [['path', 'Drive through targets'], ['constant_steer', 'Constant steer'], ['step_steer', 'Step steer'], ['sine_steer', 'Sine steer'], ['ramp_steer', 'Ramp steer']]),
      num('manoeuvre.steer_deg', 'Road-wheel steer', 'deg', -45, 45, { when: mk('constant_steer', 'step_steer'), def: 2 }),
      num('manoeuvre.step_time_s', 'Step at', 's', 0, 3600, { when: mk('step_steer'), def: 0.5 }),
      num('manoeuvre.amplitude_deg', 'Amplitude', 'deg', -45, 45, { when: mk('sine_steer'), def: 3 }),
      num('manoeuvre.period_s', 'Period', 's', 0, 100, { when: mk('sine_steer'), def: 3, minExclusive: true }),
      num('manoeuvre.rate_deg_per_s', 'Steer rate', 'deg/s', -100, 100, { when: mk('ramp_steer'), def: 0.5 }),
      num('manoeuvre.max_deg', 'Max steer', 'deg', 0, 45, { when: mk('ramp_steer'), def: 5 }),
    ],
  },
  {
    title: 'Vehicle',
    fields: [
      num('vehicle.mass_kg', 'Mass', 'kg', 0, 1e5, { minExclusive: true }),
      num('vehicle.izz_kgm2', 'Yaw inertia Izz', 'kg m²', 0, 1e6, { minExclusive: true }),
      num('vehicle.ixx_kgm2', 'Roll inertia Ixx', 'kg m²', 0, 1e6, { minExclusive: true, when: is4 }),
      num('vehicle.a_m', 'CG to front axle a', 'm', 0, 20),
      num('vehicle.b_m', 'CG to rear axle b', 'm', 0, 20),
      num('vehicle.track_front_m', 'Track front', 'm', 0, 5, { minExclusive: true, when: is4 }),
      num('vehicle.track_rear_m', 'Track rear', 'm', 0, 5, { minExclusive: true, when: is4 }),
      num('vehicle.cg_height_m', 'CG height', 'm', 0, 5, { minExclusive: true, when: is4 }),
      num('vehicle.roll_centre_front_m', 'Roll centre front', 'm', 0, 5, { when: is4, def: 0 }),
      num('vehicle.roll_centre_rear_m', 'Roll centre rear', 'm', 0, 5, { when: is4, def: 0 }),
      num('vehicle.steering_ratio', 'Steering ratio', '-', 0, 100, { minExclusive: true, def: 16 }),
    ],
  },
  {
    title: 'Tyre',
    fields: [
      sel('vehicle.tyre.kind', 'Tyre model', [['linear', 'Linear (cornering stiffness)'], ['table', 'Table (interp2)']]),
      num('vehicle.tyre.cornering_stiffness_front_n_per_rad', 'Cornering stiffness front axle', 'N/rad', 0, 1e7, { minExclusive: true, when: (s) => s.vehicle?.tyre?.kind === 'linear', def: 60000 }),
      num('vehicle.tyre.cornering_stiffness_rear_n_per_rad', 'Cornering stiffness rear axle', 'N/rad', 0, 1e7, { minExclusive: true, when: (s) => s.vehicle?.tyre?.kind === 'linear', def: 60000 }),
      sel('vehicle.tyre.table', 'Tyre table', [['avon', 'Avon 20.0x6.0-13 (racing)'], ['goodyear-fsae', 'Goodyear FSAE 20.0x6.5-13'], ['dunlop-d8', 'Dunlop D8 195/65 R15']], { when: (s) => s.vehicle?.tyre?.kind === 'table' && typeof s.vehicle.tyre.table !== 'object', def: 'avon' }),
      chk('vehicle.tyre.aligning_moment', 'Aligning moments (yaw equation)', { when: (s) => s.vehicle?.tyre?.kind === 'table' && s.vehicle.tyre.table === 'dunlop-d8', def: false }),
    ],
  },
  {
    title: 'Suspension (4DOF)',
    when: is4,
    fields: [
      num('vehicle.suspension.spring_rate_front_n_per_m', 'Spring rate front', 'N/m', 0, 1e7, { def: 0 }),
      num('vehicle.suspension.spring_rate_rear_n_per_m', 'Spring rate rear', 'N/m', 0, 1e7, { def: 0 }),
      num('vehicle.suspension.damper_rate_front_ns_per_m', 'Damper rate front', 'N s/m', 0, 1e7, { def: 0 }),
      num('vehicle.suspension.damper_rate_rear_ns_per_m', 'Damper rate rear', 'N s/m', 0, 1e7, { def: 0 }),
      num('vehicle.suspension.anti_roll_bar_front_nm_per_rad', 'Anti-roll bar front', 'N m/rad', 0, 1e7, { def: 0 }),
      num('vehicle.suspension.aux_damper_rate_ns_per_m', 'Auxiliary rear damper', 'N s/m', 0, 1e6, { def: 0 }),
      sel('vehicle.suspension.rocker', 'Aux. damper rocker', [['original', 'original (n_φ 0.3537 m)'], ['a', 'rocker A (0.564 m)'], ['b', 'rocker B (0.716 m)']], { def: 'original' }),
      sel('vehicle.suspension.rear_roll_law', 'Rear roll law', [['constant', 'constant'], ['ch4.3', 'ch. 4.3 code (roll-dependent ratios)']], { def: 'constant' }),
      num('vehicle.suspension.roll_steer_front', 'Roll steer front', 'rad/rad', -1, 1, { def: 0 }),
      num('vehicle.suspension.roll_steer_rear', 'Roll steer rear', 'rad/rad', -1, 1, { def: 0 }),
      num('vehicle.suspension.camber_with_roll_front', 'Camber with roll front', 'rad/rad', -2, 2, { def: 0 }),
      num('vehicle.suspension.camber_with_roll_rear', 'Camber with roll rear', 'rad/rad', -2, 2, { def: 0 }),
      num('vehicle.tyre.camber_stiffness_front_n_per_rad', 'Camber force coef. front', 'N/rad', 0, 1e7, { def: 0 }),
      num('vehicle.tyre.camber_stiffness_rear_n_per_rad', 'Camber force coef. rear', 'N/rad', 0, 1e7, { def: 0 }),
    ],
  },
  {
    title: 'Driver (Fuzzy Pilot)',
    when: isPath,
    fields: [
      sel('driver.fis', 'Fuzzy system', [['', 'default (D1 for 2DOF, D2 for 4DOF)'], ['path-2dof', 'D1 path-2dof (105 rules)'], ['yaw-control', 'D2 yaw-control (126 rules)']], { def: '' }),
      sel('driver.error2_sign', 'Error2 sign', [['-1', '−1: positive = path turns left after target (default)'], ['1', '+1: as eq. 5.7 printed']], { def: '-1' }),
      sel('driver.output', 'Fuzzy output', [['absolute', 'absolute steering-wheel angle'], ['incremental', 'increment per second']], { def: 'absolute' }),
      num('driver.sample_time_s', 'Controller sample time', 's', 0.0001, 1, { def: 0.01 }),
      num('driver.hit_radius_m', 'Hit radius', 'm', 0, 100, { def: 1, minExclusive: true }),
      chk('driver.speed_control', 'Speed control (D2, 4DOF)', { when: is4, def: true }),
      chk('driver.yaw_control', 'Yaw-rate control by braking (D2, 4DOF)', { when: is4, def: false }),
    ],
  },
];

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

export function validateField(f, raw) {
  if (f.type !== 'number') return null;
  if (raw === '' || raw === null || raw === undefined) return f.def !== undefined ? null : 'required';
  const v = Number(raw);
  if (!Number.isFinite(v)) return 'must be a number';
  if (f.minExclusive ? v <= f.min : v < f.min) return `must be ${f.minExclusive ? '>' : '≥'} ${f.min}`;
  if (v > f.max) return `must be ≤ ${f.max}`;
  return null;
}

/** Renders the forms for `scenario` into `root`; onChange(scenario) after each valid edit. */
export function renderParams(root, scenario, onChange) {
  root.replaceChildren();
  const errors = new Map();
  for (const g of GROUPS) {
    if (g.when && !g.when(scenario)) continue;
    const fs = document.createElement('fieldset');
    const lg = document.createElement('legend');
    lg.textContent = g.title;
    fs.append(lg);
    for (const f of g.fields) {
      if (f.when && !f.when(scenario)) continue;
      const id = 'p-' + f.key.replace(/\./g, '-');
      const row = document.createElement('div');
      row.className = 'param';
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = f.label;
      let input;
      const cur = getPath(scenario, f.key);
      if (f.type === 'select') {
        input = document.createElement('select');
        for (const [v, t] of f.options) {
          const o = document.createElement('option');
          o.value = v;
          o.textContent = t;
          input.append(o);
        }
        input.value = cur === undefined ? (f.def ?? f.options[0][0]) : String(cur);
      } else if (f.type === 'checkbox') {
        input = document.createElement('input');
        input.type = 'checkbox';
        input.checked = cur === undefined ? f.def : !!cur;
      } else {
        input = document.createElement('input');
        input.type = 'number';
        input.step = f.step;
        input.inputMode = 'decimal';
        input.value = cur === undefined ? (f.def ?? '') : cur;
        input.title = `${f.minExclusive ? '>' : '≥'} ${f.min}, ≤ ${f.max}${f.def !== undefined ? `; default ${f.def}` : ''}`;
      }
      input.id = id;
      input.dataset.key = f.key;
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = f.unit ?? '';
      const err = document.createElement('div');
      err.className = 'field-error';
      err.setAttribute('role', 'alert');
      // validates the field's text and shows the message (or clears it); returns the message
      const check = () => {
        const msg = validateField(f, input.value);
        err.textContent = msg ? `${f.label} ${msg}` : '';
        input.setAttribute('aria-invalid', msg ? 'true' : 'false');
        return msg;
      };
      const commit = () => {
        const msg = check();
        if (msg) {
          errors.set(f.key, `${f.label} ${msg}`);
          onChange(null, [...errors.values()]);
          return;
        }
        errors.delete(f.key);
        let v;
        if (f.type === 'number') v = input.value === '' ? undefined : Number(input.value);
        else if (f.type === 'checkbox') v = input.checked;
        else if (f.key === 'driver.error2_sign') v = Number(input.value);
        else v = input.value === '' ? undefined : input.value;
        setPath(scenario, f.key, v);
        fixup(scenario, f.key);
        onChange(scenario, [...errors.values()], f.key);
      };
      input.addEventListener('change', commit);
      // a value that came from a file or a link is checked as it is shown (the core checks it
      // again when it runs, and the page shows its message too)
      if (f.type === 'number' && input.value !== '') check();
      if (f.type === 'number') input.addEventListener('input', check);
      row.append(label, input, unit, err);
      fs.append(row);
    }
    root.append(fs);
  }
}

/** Keeps the scenario consistent after a structural edit (e.g. a new manoeuvre kind). */
function fixup(s, key) {
  if (key === 'manoeuvre.kind') {
    const kind = s.manoeuvre.kind;
    const keep = { kind };
    for (const g of GROUPS) for (const f of g.fields) {
      if (f.key.startsWith('manoeuvre.') && f.key !== 'manoeuvre.kind' && f.when?.({ manoeuvre: { kind } }) && f.def !== undefined) keep[f.key.slice(10)] = f.def;
    }
    if (kind === 'path') keep.points_m = s.manoeuvre.points_m ?? [[0, 0], [30, 5], [60, 0], [90, 5]];
    s.manoeuvre = keep;
    if (kind !== 'path') delete s.driver;
  }
  if (key === 'vehicle.tyre.kind') {
    const t = s.vehicle.tyre;
    s.vehicle.tyre = t.kind === 'table' ? { kind: 'table', table: 'avon' } : { kind: 'linear', cornering_stiffness_front_n_per_rad: 60000, cornering_stiffness_rear_n_per_rad: 60000 };
  }
  // only the Dunlop preset has aligning moments
  if (key === 'vehicle.tyre.table' && s.vehicle.tyre.table !== 'dunlop-d8') delete s.vehicle.tyre.aligning_moment;
  if (key === 'model' && s.model === '2dof' && s.driver) {
    delete s.driver.speed_control;
    delete s.driver.yaw_control;
  }
  if (s.driver && s.driver.fis === undefined) delete s.driver.fis;
  if (s.driver && Object.keys(s.driver).length === 0) delete s.driver;
}
