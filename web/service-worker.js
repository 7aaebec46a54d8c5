// The site's service worker, for static hosts (GitHub Pages) that send no cross-origin isolation
// headers: it adds COOP and COEP to the site's responses, so that the page is cross-origin isolated
// and runs the pthreads build on two threads; and it keeps a copy of every file it fetches, so that
// a classroom without network opens the site after a first visit. A page opened with ?coi=0 (and
// what it loads) gets its responses as the host sent them.
'use strict';
const kCache = 'normals-lab';
const off = (url) => /[?&]coi=0(?![^&#?])/.test(new URL(url).search);

self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (event) => event.waitUntil(self.clients.claim()));

// The response with the isolation headers (and CORP, which require-corp asks of every resource).
function isolated(response) {
  if (response.status === 0) return response;  // opaque: nothing to add to
  const headers = new Headers(response.headers);
  headers.set('Cross-Origin-Opener-Policy', 'same-origin');
  headers.set('Cross-Origin-Embedder-Policy', 'require-corp');
  headers.set('Cross-Origin-Resource-Policy', 'same-origin');
  return new Response(response.body, { status: response.status, statusText: response.statusText, headers });
}

// The network's response, kept for later; without network, the copy kept (a HEAD as its GET).
async function fetchKept(request) {
  const cache = await caches.open(kCache);
  try {
    const response = await fetch(request);
    if (request.method === 'GET' && response.ok) await cache.put(request, response.clone());
    return response;
  } catch (error) {
    const kept = await cache.match(request.url, { ignoreSearch: request.mode === 'navigate', ignoreMethod: true });
    if (kept) return kept;
    throw error;
  }
}

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (new URL(request.url).origin !== self.location.origin || (request.method !== 'GET' && request.method !== 'HEAD'))
    return;
  event.respondWith((async () => {
    const response = await fetchKept(request);
    const page = request.mode === 'navigate' ? request.url : (await self.clients.get(event.clientId))?.url;
    return page && off(page) ? response : isolated(response);
  })());
});
