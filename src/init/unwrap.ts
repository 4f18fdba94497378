// A fresh non-overlapping UV layout for a model whose UV sets cannot hold one atlas (or that has
// none), made by xatlas (github.com/jpcy/xatlas, MIT: charts by surface, parameterised, packed at a
// uniform texel density) through its WebAssembly build (xatlasjs). The CLI and the browser's init
// worker each load xatlas their own way (tools/init/xatlasNode.ts, src/workers/xatlasWeb.ts) behind
// one Unwrapper; this module cuts the primitives into pieces xatlas takes (16-bit indices), and puts
// its answer back into the glTF: every primitive's vertices split along the new seams (each attribute,
// morph targets too, copied through the vertex's origin) and the layout added as a new TEXCOORD set.
import { Accessor, type Document, type Node, type Primitive } from '@gltf-transform/core';
import { trianglesOf } from './uvSets';
import { InitError } from './initError';

/** One piece for xatlas: positions (x, y, z per vertex, in metres-like world units) and triangles. */
export interface UnwrapPiece {
  positions: Float32Array;
  /** Triangle corners, indices into positions (each below 65536). */
  indices: Uint16Array;
}

/** xatlas's answer for one piece: its vertices (split at seams) with their origin and UV. */
export interface UnwrappedPiece {
  /** Triangle corners into the new vertices. */
  indices: Uint32Array;
  /** For each new vertex, the piece vertex it comes from. */
  origin: Uint32Array;
  /** UV of each new vertex, 0..1 over the atlas's width and height. */
  uv: Float32Array;
}

export interface UnwrapLayout {
  pieces: UnwrappedPiece[];
  /** The packed atlas's size in xatlas texels (UVs are normalised by each side). */
  width: number;
  height: number;
}

export interface Unwrapper {
  /** What it is, for the log ("xatlas 0.2.0 (WebAssembly)"). */
  name: string;
  /** One atlas for all pieces: resolution is the atlas side in texels, padding the gutter between charts. */
  unwrap(pieces: UnwrapPiece[], options: { resolution: number; padding: number }): Promise<UnwrapLayout>;
}

/**
 * Vertices per piece: xatlas's wasm build takes 16-bit indices in and (through its JS wrapper in the
 * browser) gives 16-bit ones back, and its seams add vertices; a third of the range leaves room for
 * them (a piece that still overflows is an error naming it).
 */
export const MAX_PIECE_VERTICES = 21845;
const MAX_INDEX = 65535;

interface PieceOf {
  prim: number;
  /** Piece vertex -> primitive vertex. */
  vertex: Uint32Array;
  /** Which of the primitive's triangles this piece holds, in order. */
  triangles: Uint32Array;
}

/** The world matrix of the first node that draws each mesh (identity where none does). */
function worldMatrices(document: Document): Map<unknown, readonly number[]> {
  const out = new Map<unknown, readonly number[]>();
  for (const scene of document.getRoot().listScenes()) {
    scene.traverse((node: Node) => {
      const mesh = node.getMesh();
      if (mesh && !out.has(mesh)) out.set(mesh, node.getWorldMatrix());
    });
  }
  return out;
}

/** Cuts a primitive's triangles into pieces of at most maxVertices distinct vertices, in order. */
export function cutIntoPieces(triangles: Uint32Array, maxVertices: number): { vertex: Uint32Array; triangles: Uint32Array; local: Uint16Array }[] {
  const pieces: { vertex: Uint32Array; triangles: Uint32Array; local: Uint16Array }[] = [];
  const localOf = new Map<number, number>();
  let vertices: number[] = [];
  let tris: number[] = [];
  let local: number[] = [];
  const flush = (): void => {
    if (!tris.length) return;
    pieces.push({ vertex: Uint32Array.from(vertices), triangles: Uint32Array.from(tris), local: Uint16Array.from(local) });
    localOf.clear();
    vertices = [];
    tris = [];
    local = [];
  };
  const count = triangles.length / 3;
  for (let t = 0; t < count; t++) {
    let fresh = 0;
    for (let c = 0; c < 3; c++) if (!localOf.has(triangles[t * 3 + c])) fresh++;
    if (vertices.length + fresh > maxVertices) flush();
    for (let c = 0; c < 3; c++) {
      const v = triangles[t * 3 + c];
      let l = localOf.get(v);
      if (l === undefined) {
        l = vertices.length;
        localOf.set(v, l);
        vertices.push(v);
      }
      local.push(l);
    }
    tris.push(t);
  }
  flush();
  return pieces;
}

/** Copies accessor `acc` through `origin` (new vertex -> old vertex) into a new float or same-type accessor. */
function gather(document: Document, acc: Accessor, origin: Uint32Array): Accessor {
  const size = acc.getElementSize();
  const src = acc.getArray();
  if (!src) throw new InitError(`an attribute accessor "${acc.getName()}" has no data`);
  const Ctor = src.constructor as new (n: number) => typeof src;
  const out = new Ctor(origin.length * size);
  for (let i = 0; i < origin.length; i++) {
    const o = origin[i] * size;
    for (let k = 0; k < size; k++) out[i * size + k] = src[o + k];
  }
  return document.createAccessor(acc.getName()).setType(acc.getType()).setArray(out).setNormalized(acc.getNormalized()).setBuffer(acc.getBuffer());
}

export interface UnwrapReport {
  /** The new UV set every primitive now has. */
  set: number;
  pieces: number;
  verticesBefore: number;
  verticesAfter: number;
  ms: number;
  name: string;
}

/**
 * Unwraps every primitive into one fresh layout, written as TEXCOORD_<set> (set: the lowest index
 * above every set any primitive has); vertices are split along the new seams, every other attribute
 * (and morph target) copied through. Positions go to xatlas in world units of the first node that
 * draws each mesh, so the texel density is the same over the whole model.
 */
export async function unwrapPrimitives(
  document: Document,
  prims: Primitive[],
  unwrapper: Unwrapper,
  options: { atlasSize: number; gutterPx: number },
): Promise<UnwrapReport> {
  const t0 = performance.now();
  let set = 0;
  for (const p of prims) for (let s = 0; s < 8; s++) if (p.getAttribute(`TEXCOORD_${s}`)) set = Math.max(set, s + 1);
  if (set > 7) throw new InitError('every primitive already has 8 UV sets (TEXCOORD_0..7): there is no room for a fresh layout');
  const matrices = worldMatrices(document);
  const meshOf = new Map<Primitive, unknown>();
  for (const mesh of document.getRoot().listMeshes()) for (const p of mesh.listPrimitives()) meshOf.set(p, mesh);
  const pieces: UnwrapPiece[] = [];
  const owners: PieceOf[] = [];
  let verticesBefore = 0;
  const el = [0, 0, 0];
  prims.forEach((prim, pi) => {
    const position = prim.getAttribute('POSITION')!;
    verticesBefore += position.getCount();
    const m = matrices.get(meshOf.get(prim)) ?? [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    for (const cut of cutIntoPieces(trianglesOf(prim), MAX_PIECE_VERTICES)) {
      const positions = new Float32Array(cut.vertex.length * 3);
      for (let i = 0; i < cut.vertex.length; i++) {
        const [x, y, z] = position.getElement(cut.vertex[i], el);
        positions[i * 3] = m[0] * x + m[4] * y + m[8] * z + m[12];
        positions[i * 3 + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
        positions[i * 3 + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
      }
      pieces.push({ positions, indices: cut.local });
      owners.push({ prim: pi, vertex: cut.vertex, triangles: cut.triangles });
    }
  });
  const layout = await unwrapper.unwrap(pieces, { resolution: options.atlasSize, padding: options.gutterPx });
  if (layout.pieces.length !== pieces.length) throw new InitError(`${unwrapper.name} returned ${layout.pieces.length} meshes for ${pieces.length}`);
  // xatlas normalises UVs by its atlas's width and height; the app's atlas is square: scale both by
  // the longer side so a chart keeps its shape (the layout then fills the square's one side).
  const side = Math.max(layout.width, layout.height, 1);
  const su = layout.width / side, sv = layout.height / side;
  let verticesAfter = 0;
  prims.forEach((prim, pi) => {
    const mine = layout.pieces.map((p, i) => ({ p, owner: owners[i] })).filter((x) => x.owner.prim === pi);
    const total = mine.reduce((n, x) => n + x.p.origin.length, 0);
    const corners = mine.reduce((n, x) => n + x.p.indices.length, 0);
    const origin = new Uint32Array(total);
    const uv = new Float32Array(total * 2);
    const indices = new Uint32Array(corners);
    let v = 0, c = 0;
    for (const { p, owner } of mine) {
      if (p.indices.length !== owner.triangles.length * 3) throw new InitError(`${unwrapper.name} changed a piece's triangle count (${owner.triangles.length} -> ${p.indices.length / 3})`);
      for (let i = 0; i < p.origin.length; i++) {
        if (p.origin[i] >= owner.vertex.length) throw new InitError(`${unwrapper.name} returned a vertex from outside its piece`);
        origin[v + i] = owner.vertex[p.origin[i]];
        uv[(v + i) * 2] = p.uv[i * 2] * su;
        uv[(v + i) * 2 + 1] = p.uv[i * 2 + 1] * sv;
      }
      for (let i = 0; i < p.indices.length; i++) indices[c + i] = v + p.indices[i];
      v += p.origin.length;
      c += p.indices.length;
    }
    for (const semantic of prim.listSemantics()) {
      const acc = prim.getAttribute(semantic)!;
      prim.setAttribute(semantic, gather(document, acc, origin));
      if (acc.listParents().length <= 1) acc.dispose();
    }
    for (const target of prim.listTargets()) {
      for (const semantic of target.listSemantics()) {
        const acc = target.getAttribute(semantic)!;
        target.setAttribute(semantic, gather(document, acc, origin));
        if (acc.listParents().length <= 1) acc.dispose();
      }
    }
    const buffer = prim.getAttribute('POSITION')!.getBuffer();
    prim.setAttribute(`TEXCOORD_${set}`, document.createAccessor('fadeatlas-unwrap').setType('VEC2').setArray(uv).setBuffer(buffer));
    const old = prim.getIndices();
    prim.setIndices(document.createAccessor().setType('SCALAR').setArray(total <= MAX_INDEX + 1 ? Uint16Array.from(indices) : indices).setBuffer(buffer));
    if (old && old.listParents().length <= 1) old.dispose();
    verticesAfter += total;
  });
  return { set, pieces: pieces.length, verticesBefore, verticesAfter, ms: performance.now() - t0, name: unwrapper.name };
}

/** Checks xatlas's raw answer for one piece and copies it out of the module's memory. */
export function checkedPiece(indices: ArrayLike<number>, origin: ArrayLike<number>, uv: ArrayLike<number>, pieceVertices: number, name: string): UnwrappedPiece {
  if (origin.length > MAX_INDEX + 1) throw new InitError(`${name}: a piece grew to ${origin.length} vertices at its seams, more than 16-bit indices reach; report this model`);
  for (let i = 0; i < origin.length; i++) if (!(origin[i] < pieceVertices)) throw new InitError(`${name}: vertex ${i} comes from outside its piece`);
  for (let i = 0; i < indices.length; i++) if (!(indices[i] < origin.length)) throw new InitError(`${name}: a triangle names vertex ${indices[i]} of ${origin.length}`);
  return { indices: Uint32Array.from(indices), origin: Uint32Array.from(origin), uv: Float32Array.from(uv) };
}
