// Share links. The contract's form, index.html#s=<base64url, no padding, of the UTF-8 scenario
// JSON>, always opens. Links the page makes use #z=<base64url of the raw-DEFLATE-compressed
// JSON> (the browser's CompressionStream; about half as long), or #s= where a browser has no
// CompressionStream.
export const MAX_LINK_CHARS = 200_000;
// a compressed link may not unpack to more than this (a "zip bomb" link)
export const MAX_SCENARIO_BYTES = 4_000_000;

function toB64url(bytes) {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromB64url(data) {
  const b64 = data.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (data.length % 4)) % 4);
  return Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
}

export function encodeScenario(obj) {
  return toB64url(new TextEncoder().encode(JSON.stringify(obj)));
}

async function pipeBytes(bytes, transform, limit = Infinity) {
  const reader = new Blob([bytes]).stream().pipeThrough(transform).getReader();
  const parts = [];
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    n += value.length;
    if (n > limit) {
      await reader.cancel();
      throw new Error(`it unpacks to more than ${limit} bytes`);
    }
    parts.push(value);
  }
  const out = new Uint8Array(n);
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

export async function encodeScenarioCompressed(obj) {
  const bytes = new TextEncoder().encode(JSON.stringify(obj));
  return toB64url(await pipeBytes(bytes, new CompressionStream('deflate-raw')));
}

function parseScenario(bytes) {
  const text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  const obj = JSON.parse(text);
  if (typeof obj !== 'object' || obj === null || Array.isArray(obj)) return { error: 'The link does not hold a scenario object.' };
  return { scenario: obj };
}

/** Decodes `#s=...` or `#z=...`; resolves to {scenario}, {error} or {none} (never rejects). */
export async function decodeHash(hash) {
  const m = /^#?([sz])=(.*)$/.exec(hash || '');
  if (!m) return { none: true };
  const [, kind, data] = m;
  if (data.length > MAX_LINK_CHARS) return { error: `The link is too long (${data.length} characters; at most ${MAX_LINK_CHARS}).` };
  if (!/^[A-Za-z0-9_-]*$/.test(data)) return { error: 'The link is damaged: it contains characters that base64url does not use.' };
  try {
    let bytes = fromB64url(data);
    if (kind === 'z') {
      if (typeof DecompressionStream === 'undefined') return { error: 'This browser cannot open compressed (#z=) links; ask for a #s= link.' };
      bytes = await pipeBytes(bytes, new DecompressionStream('deflate-raw'), MAX_SCENARIO_BYTES);
    }
    return parseScenario(bytes);
  } catch (e) {
    return { error: `The link is damaged and cannot be read (${e.message}).` };
  }
}

/** The link to this scenario: #z= where the browser can compress, else #s=. */
export async function shareUrl(obj) {
  const u = new URL(location.href);
  let hash = 's=' + encodeScenario(obj);
  if (typeof CompressionStream !== 'undefined') {
    try {
      const z = 'z=' + (await encodeScenarioCompressed(obj));
      if (z.length < hash.length) hash = z;
    } catch {
      // keep the uncompressed link
    }
  }
  u.hash = hash;
  return u.toString();
}
