// The Drivers tab: the scenario driven by each chosen steering law, overlaid as runs, with one
// table of the metrics every driver is judged by (the core computes them: the same summary
// keys as `handsim compare`). The kinds and their labels come from the schema.

/** The table's metrics: [summary key or function, name, unit, digits, what it means]. */
const COLUMNS = [
  [(s) => `${s.targets_reached} / ${s.targets_total}`, 'Targets hit', '', null, 'targets passed within the hit radius'],
  [(s) => Math.max(0, ...s.miss_m), 'Worst miss', 'm', 2, 'the largest closest approach to a target'],
  ['time_s', 'Time', 's', 2, 'simulated time to the end of the run'],
  ['distance_m', 'Distance', 'm', 1, 'path length driven'],
  ['cross_track_rms_m', 'Cross-track RMS', 'm', 2, 'distance of the CG from the polyline through the start and the targets, RMS'],
  ['cross_track_max_m', 'Cross-track max', 'm', 2, 'its largest value'],
  ['heading_error_rms_deg', 'Heading error RMS', 'deg', 1, 'heading minus the nearest segment’s, RMS'],
  ['steer_rate_rms_degps', 'Steering rate RMS', 'deg/s', 0, 'steering-wheel rate between the driver’s samples, RMS: the steering effort'],
  ['max_lat_acc_mps2', 'Peak lat. acc.', 'm/s²', 2, 'largest lateral acceleration'],
  [(s) => (s.lost_control ? 'yes' : 'no'), 'Lost control', '', null, 'the run ended beyond a limit (see its warnings)'],
];

/** The chosen kinds' checkboxes into `root`, from the schema's driver.kind options. */
export function renderKindPicker(root, kindKey) {
  root.replaceChildren();
  for (const o of kindKey.options) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = true;
    box.value = o.value;
    box.dataset.testid = `compare-kind-${o.value}`;
    label.append(box, ` ${o.label}`);
    root.append(label);
  }
}

export function chosenKinds(root) {
  return [...root.querySelectorAll('input[type=checkbox]')].filter((b) => b.checked).map((b) => b.value);
}

/** The metrics table of `rows` ([{kind, label, color, dash, summary}]) into `root`: one row
 * per metric, one column per driver (a few drivers side by side fit a narrow panel). */
export function renderTable(root, rows) {
  const tbl = document.createElement('table');
  tbl.className = 'compare-table';
  tbl.dataset.testid = 'compare-table';
  const head = document.createElement('tr');
  head.append(document.createElement('th'));
  for (const r of rows) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.dataset.kind = r.kind;
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.borderTop = `3px ${r.dash?.length ? 'dashed' : 'solid'} ${r.color}`;
    th.append(swatch, document.createElement('br'), r.label);
    head.append(th);
  }
  tbl.append(head);
  for (const [key, name, unit, digits, what] of COLUMNS) {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = unit ? `${name} (${unit})` : name;
    th.title = what;
    tr.append(th);
    for (const r of rows) {
      const td = document.createElement('td');
      td.dataset.kind = r.kind;
      const v = typeof key === 'function' ? key(r.summary) : r.summary[key];
      if (typeof key === 'string') {
        td.dataset.key = key;
        td.dataset.value = String(v);
      }
      td.textContent = typeof v === 'number' && digits !== null ? v.toFixed(digits) : String(v ?? '—');
      tr.append(td);
    }
    tbl.append(tr);
  }
  root.replaceChildren(tbl);
}

/** CSV as `handsim compare` writes it: driver, then every scalar summary key by name. */
export function compareCsv(rows) {
  const keys = [...new Set(rows.flatMap((r) => Object.keys(r.summary).filter((k) => ['number', 'boolean', 'string'].includes(typeof r.summary[k]))))].sort();
  const cell = (v) => {
    if (v === undefined || v === null) return '';
    const s = String(v);
    return /[",\n\r]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
  };
  const lines = [['driver', ...keys].join(',')];
  for (const r of rows) lines.push([r.kind, ...keys.map((k) => cell(r.summary[k]))].join(','));
  return lines.join('\n') + '\n';
}
