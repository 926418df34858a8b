// Small DOM helpers shared by the panels built in code.

export function el(tag, cls = '', text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
export function td(child) {
  const c = el('td');
  c.append(child);
  return c;
}
export function opt(v, t) {
  const o = document.createElement('option');
  o.value = v;
  o.textContent = t;
  return o;
}
export function label(text, input) {
  const l = el('label', 'fz-label');
  l.append(document.createTextNode(text + ' '), input);
  return l;
}
export function button(text, testid, title, onclick) {
  const b = el('button', '', text);
  if (testid) b.dataset.testid = testid;
  b.title = title;
  b.onclick = onclick;
  return b;
}
/** A value rounded for reading: 4 significant digits, and 0 for what is 0 to rounding. */
export function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  if (Math.abs(v) < 1e-9) return '0';
  return String(Number(v.toPrecision(4)));
}
