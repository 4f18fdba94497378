// Kiosk offline support: registers the service worker (built apps only: never under the dev
// server, so HMR is untouched) and has it precache the chosen objects. Progress is published on
// <html data-offline="…">: registering, caching, ready, error (with a console warning), or off.
import { assetPaths, planDetailCube, type ObjectManifest } from '../dataset';
import { activeBudget } from '../render/budgetState';
import { fetchBytes } from '../render/imagePixels';
import { fetchIndex, fetchManifest } from './objectSource';
import type { PrecacheReply, PrecacheRequest } from '../sw/serviceWorker';

export interface OfflineOptions {
  /** Index ids of the objects to keep available offline. */
  objects: string[];
  /** The GPU-copy format this kiosk's GPU samples (the others are not cached); null: none. */
  gpuFormat: 'astc4x4' | 'bc7' | null;
}

export type OfflineStatus = 'off' | 'registering' | 'caching' | 'ready' | 'error';

function setStatus(status: OfflineStatus): void {
  document.documentElement.dataset.offline = status;
}

/** A .gltf (not .glb) names its buffers and images itself; those files must travel with it. */
async function gltfDependencies(gltfUrl: URL): Promise<URL[]> {
  if (!/\.gltf$/i.test(gltfUrl.pathname)) return [];
  const response = await fetch(gltfUrl);
  if (!response.ok) throw new Error(`${gltfUrl.pathname}: HTTP ${response.status}`);
  const json = (await response.json()) as { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
  return [...(json.buffers ?? []), ...(json.images ?? [])]
    .map((x) => x.uri)
    .filter((u): u is string => !!u && !u.startsWith('data:'))
    .map((u) => new URL(u, gltfUrl));
}

async function objectUrls(manifest: ObjectManifest, baseUrl: URL, gpuFormat: OfflineOptions['gpuFormat']): Promise<URL[]> {
  // A scan over the page's budget is never fetched by the page (it models the bake's sample), so it
  // is not kept either: the sample and the bake's index are, as the page would read them.
  const skipped = new Set<string>();
  const extra: string[] = [];
  for (const [i, h] of (manifest.hyperspectral ?? []).entries()) {
    const plan = await planDetailCube(fetchBytes, baseUrl.href, manifest, h.id, activeBudget());
    if (plan.whole) continue;
    skipped.add(`hyperspectral[${i}].data`).add(`hyperspectral[${i}].tiff`);
    extra.push(plan.files.index, plan.files.header, plan.files.data);
  }
  // Of the GPU copies only the ones this GPU samples: the others would never be read here.
  const files = assetPaths(manifest)
    .filter((a) => !skipped.has(a.field))
    .filter((a) => !/\.gpu\.[^.]+$/.test(a.field) || a.field.endsWith(`.gpu.${gpuFormat}`))
    .map((a) => a.path);
  return [...[...files, ...extra].map((p) => new URL(p, baseUrl)), ...(await gltfDependencies(new URL(manifest.model.gltf, baseUrl)))];
}

function ask(worker: ServiceWorker, request: PrecacheRequest): Promise<PrecacheReply> {
  return new Promise((resolvePromise) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = (e: MessageEvent<PrecacheReply>) => resolvePromise(e.data);
    worker.postMessage(request, [channel.port2]);
  });
}

export async function startOffline(options: OfflineOptions): Promise<void> {
  // import.meta.hot, not env.PROD: the e2e build runs under Vitest (NODE_ENV=test, so PROD is
  // false) yet is a real build with sw.js; only the dev server has HMR and no sw.js.
  if (import.meta.hot || !('serviceWorker' in navigator)) {
    setStatus('off');
    return;
  }
  try {
    setStatus('registering');
    const scope = new URL('./', document.baseURI);
    await navigator.serviceWorker.register(new URL('sw.js', scope), { scope: scope.href });
    const registration = await navigator.serviceWorker.ready;
    const worker = registration.active;
    if (!worker) throw new Error('the service worker did not become active');
    setStatus('caching');
    const index = (await fetchIndex()).entries;
    const urls: URL[] = [];
    const refresh: URL[] = [new URL('datasets/index.json', scope)];
    for (const id of options.objects) {
      const entry = index.find((e) => e.id === id);
      if (!entry) throw new Error(`kioskObjects names "${id}", which is not in datasets/index.json`);
      const { manifest, baseUrl } = await fetchManifest(entry);
      refresh.push(new URL(entry.path, new URL('datasets/', scope)));
      urls.push(...(await objectUrls(manifest, baseUrl, options.gpuFormat)));
    }
    const outside = [...urls, ...refresh].find((u) => u.origin !== location.origin || !u.href.startsWith(scope.href));
    if (outside) throw new Error(`${outside.href} is outside the app's folder and cannot be kept offline`);
    const reply = await ask(worker, { type: 'fadeatlas-precache', urls: urls.map((u) => u.href), refresh: refresh.map((u) => u.href) });
    if (!reply.ok) throw new Error(reply.error ?? 'the service worker could not cache the objects');
    document.documentElement.dataset.offlineFiles = String(reply.fetched + reply.alreadyCached);
    setStatus('ready');
  } catch (e) {
    console.warn('fadeatlas: offline precache failed:', (e as Error)?.message ?? e);
    setStatus('error');
  }
}
