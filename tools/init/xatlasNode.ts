// xatlas for the CLI: the Node build of xatlasjs (its Emscripten module, which reads xatlas.wasm
// beside it), driven through the module's own bindings so that its 32-bit outputs are read whole.
// The browser's init worker runs the same wasm through src/workers/xatlasWeb.ts.
import { createRequire } from 'node:module';
import { checkedPiece, type UnwrapLayout, type Unwrapper, type UnwrapPiece } from '../../src/init/unwrap';
import { XATLAS_CHART_OPTIONS, xatlasPackOptions } from '../../src/init/xatlasOptions';

interface MeshDesc { meshId: number; indexOffset: number; positionOffset: number }
interface MeshData { newVertexCount: number; newIndexCount: number; indexOffset: number; originalIndexOffset: number; uvOffset: number; subMeshes: { delete(): void } }
interface XatlasModule {
  HEAPU16: Uint16Array;
  HEAPU32: Uint32Array;
  HEAPF32: Float32Array;
  createAtlas(): void;
  createMesh(vertexCount: number, indexCount: number, normals: boolean, uvs: boolean): MeshDesc;
  addMesh(): number;
  generateAtlas(chart: object, pack: object): void;
  getAtlas(): { width: number; height: number; atlasCount: number };
  getMeshData(id: number): MeshData;
  destroyMeshData(d: MeshData): void;
  destroyAtlas(): void;
}

const require = createRequire(import.meta.url);
let modulePromise: Promise<XatlasModule> | null = null;

function xatlasModule(): Promise<XatlasModule> {
  modulePromise ??= (require('xatlasjs/dist/node/xatlas.js') as (args: object) => Promise<XatlasModule>)({ print: () => {}, printErr: () => {} });
  return modulePromise;
}

const VERSION = (require('xatlasjs/package.json') as { version: string }).version;

export const xatlasNode: Unwrapper = {
  name: `xatlas (xatlasjs ${VERSION}, WebAssembly)`,
  async unwrap(pieces: UnwrapPiece[], options): Promise<UnwrapLayout> {
    const m = await xatlasModule();
    m.createAtlas();
    try {
      const ids: number[] = [];
      for (const [i, p] of pieces.entries()) {
        const desc = m.createMesh(p.positions.length / 3, p.indices.length, false, false);
        m.HEAPU16.set(p.indices, desc.indexOffset / 2);
        m.HEAPF32.set(p.positions, desc.positionOffset / 4);
        const status = m.addMesh();
        if (status !== 0) throw new Error(`xatlas could not take piece ${i} (${p.indices.length / 3} triangles): error ${status}`);
        ids.push(desc.meshId);
      }
      m.generateAtlas(XATLAS_CHART_OPTIONS, xatlasPackOptions(options));
      const atlas = m.getAtlas();
      if (atlas.atlasCount !== 1) throw new Error(`xatlas packed the charts into ${atlas.atlasCount} atlases, not one`);
      const out = ids.map((id, i) => {
        const d = m.getMeshData(id);
        try {
          const n = d.newVertexCount;
          return checkedPiece(
            m.HEAPU32.subarray(d.indexOffset / 4, d.indexOffset / 4 + d.newIndexCount),
            m.HEAPU32.subarray(d.originalIndexOffset / 4, d.originalIndexOffset / 4 + n),
            m.HEAPF32.subarray(d.uvOffset / 4, d.uvOffset / 4 + 2 * n),
            pieces[i].positions.length / 3,
            'xatlas',
          );
        } finally {
          m.destroyMeshData(d);
          d.subMeshes.delete();
        }
      });
      return { pieces: out, width: atlas.width, height: atlas.height };
    } finally {
      m.destroyAtlas();
    }
  },
};
