// Share links: index.html#s=<base64url, no padding, of the UTF-8 scenario JSON>.
export const MAX_LINK_CHARS = 200_000;

export function encodeScenario(obj) {
  const bytes = new TextEncoder().encode(JSON.stringify(obj));
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** Decodes `#s=...`; returns {scenario} or {error} (never throws). */
export function decodeHash(hash) {
  const m = /^#?s=(.*)$/.exec(hash || '');
  if (!m) return { none: true };
  const data = m[1];
  if (data.length > MAX_LINK_CHARS) return { error: `The link is too long (${data.length} characters; at most ${MAX_LINK_CHARS}).` };
  if (!/^[A-Za-z0-9_-]*$/.test(data)) return { error: 'The link is damaged: it contains characters that base64url does not use.' };
  try {
    const b64 = data.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (data.length % 4)) % 4);
    const bin = atob(b64);
    const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
    const text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
    const obj = JSON.parse(text);
    if (typeof obj !== 'object' || obj === null || Array.isArray(obj)) return { error: 'The link does not hold a scenario object.' };
    return { scenario: obj };
  } catch (e) {
    return { error: `The link is damaged and cannot be read (${e.message}).` };
  }
}

export function shareUrl(obj) {
  const u = new URL(location.href);
  u.hash = 's=' + encodeScenario(obj);
  return u.toString();
}
