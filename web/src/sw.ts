/// <reference lib="webworker" />
// Offline after the first visit: the whole site is cached on install (the list is filled in at
// build time by vite.config.ts) and then served cache-first; a new build brings a new cache.
declare const self: ServiceWorkerGlobalScope;

const PRECACHE = '__PRECACHE_LIST__' as unknown as string[];
const VERSION = '__PRECACHE_VERSION__' as unknown as string;
const CACHE = `cobweb-${hash(String(VERSION))}`;

function hash(text: string): string {
  let h = 2166136261;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 16777619);
  return (h >>> 0).toString(36);
}

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(Array.isArray(PRECACHE) ? PRECACHE : [])).then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('cobweb-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || url.origin !== self.location.origin) return;
  // The page itself goes to the network first so a new build shows up; everything else is
  // content-hashed and served from the cache.
  const isPage = request.mode === 'navigate';
  event.respondWith(isPage ? networkFirst(request) : cacheFirst(request));
});

async function networkFirst(request: Request): Promise<Response> {
  try {
    const response = await fetch(request);
    if (response.ok) {
      const cache = await caches.open(CACHE);
      await cache.put(new URL('./', self.location.href).href, response.clone());
    }
    return response;
  } catch {
    const cached = (await caches.match(request, { ignoreSearch: true, ignoreVary: true })) ?? (await caches.match(new URL('./', self.location.href).href));
    return cached ?? Response.error();
  }
}

async function cacheFirst(request: Request): Promise<Response> {
  const cached = await caches.match(request, { ignoreSearch: true, ignoreVary: true });
  if (cached) return cached;
  return fetch(request);
}
