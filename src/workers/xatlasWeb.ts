// xatlas for the browser's init worker: xatlasjs's web build is itself a worker script (its
// Emscripten module behind a Comlink-exposed Api class), served with its WASM from the app's own
// decoders/xatlas/ folder (vite.config.ts). Its getAtlas() hands back 16-bit indices; the pieces
// unwrap.ts cuts stay far below that, and checkedPiece refuses an answer that would not fit.
import { proxy, wrap, type Remote } from 'comlink';
import { checkedPiece, type UnwrapLayout, type Unwrapper, type UnwrapPiece } from '../init/unwrap';
import { XATLAS_CHART_OPTIONS, xatlasPackOptions } from '../init/xatlasOptions';

interface AtlasMesh { index: Uint16Array; oldIndexes: Uint16Array; vertex: { coords1: Float32Array } }
interface XatlasApi {
  loaded: boolean;
  createAtlas(): void;
  addMesh(indexes: Uint16Array, vertices: Float32Array, normals: null, coords: null, meshObj: number, useNormals: boolean, useCoords: boolean, scale: number): { meshId: number } | null;
  generateAtlas(chart: object, pack: object, returnMeshes: boolean): { width: number; height: number; atlasCount: number; meshes: AtlasMesh[] };
  destroyAtlas(): void;
}
type XatlasApiClass = new (onLoad: () => void, locateFile: (path: string, dir: string) => string, onProgress: (mode: number, counter: number) => void) => XatlasApi;

/** Waits for a condition the worker reports, polling (the Api has no promise for its module's load). */
async function until(check: () => Promise<boolean>, what: string, timeoutMs = 30_000): Promise<void> {
  const t0 = performance.now();
  while (!(await check())) {
    if (performance.now() - t0 > timeoutMs) throw new Error(`xatlas: ${what} did not happen within ${timeoutMs / 1000} s`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

/** The unwrapper for the app whose decoders/ folder is at `decoderBase` (absolute URL ending in '/'). */
export function xatlasWeb(decoderBase: string): Unwrapper {
  const folder = new URL('xatlas/', decoderBase).href;
  return {
    name: 'xatlas (xatlasjs, WebAssembly in a worker)',
    async unwrap(pieces: UnwrapPiece[], options): Promise<UnwrapLayout> {
      const worker = new Worker(folder + 'xatlas.js');
      const failed = new Promise<never>((_, reject) => {
        worker.addEventListener('error', (e) => reject(new Error(`xatlas's worker (${folder}xatlas.js) failed: ${e.message || 'it could not be loaded'}`)));
      });
      try {
        const Api = wrap<XatlasApiClass>(worker);
        const work = (async () => {
          const api: Remote<XatlasApi> = await new Api(proxy(() => {}), proxy((path: string, dir: string) => (path === 'xatlas.wasm' ? folder + path : dir + path)), proxy(() => {}));
          await until(async () => (await api.loaded) === true, 'loading xatlas.wasm');
          await api.createAtlas();
          for (const [i, p] of pieces.entries()) {
            const added = await api.addMesh(p.indices, p.positions, null, null, i, false, false, 1);
            if (!added) throw new Error(`xatlas could not take piece ${i} (${p.indices.length / 3} triangles)`);
          }
          const atlas = await api.generateAtlas(XATLAS_CHART_OPTIONS, xatlasPackOptions(options), true);
          if (atlas.atlasCount !== 1) throw new Error(`xatlas packed the charts into ${atlas.atlasCount} atlases, not one`);
          const out = atlas.meshes.map((m, i) => checkedPiece(m.index, m.oldIndexes, m.vertex.coords1, pieces[i].positions.length / 3, 'xatlas'));
          // Its leak check can be missing from a build; the worker goes away below either way.
          await api.destroyAtlas().catch(() => {});
          return { pieces: out, width: atlas.width, height: atlas.height };
        })();
        return await Promise.race([work, failed]);
      } finally {
        worker.terminate();
      }
    },
  };
}
