// The service worker: the page works without a network after one visit (classroom networks
// fail). Network first, so that a new build is picked up when online; the cache answers when
// the network does not.
const CACHE = 'handsim-web';
const FILES = [
  './',
  'index.html',
  'manifest.webmanifest',
  'handsim.js',
  'handsim_bg.wasm',
  'vendor/uPlot.esm.js',
  'vendor/uPlot.min.css',
  'www/style.css',
  'www/icon.svg',
  'www/bridge.js',
  'www/dom.js',
  'www/drivers.js',
  'www/fuzzy-panel.js',
  'www/fuzzy-tune.js',
  'www/lessons.js',
  'www/main.js',
  'www/params.js',
  'www/plots.js',
  'www/share.js',
  'www/tests-panel.js',
  'www/track.js',
  'www/ui.js',
  'www/worker.js',
  'www/xyplot.js',
];

self.addEventListener('install', (e) => {
  self.skipWaiting();
  e.waitUntil(caches.open(CACHE).then((c) => c.addAll(FILES)));
});
self.addEventListener('activate', (e) => e.waitUntil(self.clients.claim()));
self.addEventListener('fetch', (e) => {
  if (e.request.method !== 'GET') return;
  e.respondWith(
    fetch(e.request)
      .then((r) => {
        if (r.ok) {
          const copy = r.clone();
          caches.open(CACHE).then((c) => c.put(e.request, copy));
        }
        return r;
      })
      .catch(() => caches.match(e.request, { ignoreSearch: true }).then((r) => r ?? Response.error())),
  );
});
