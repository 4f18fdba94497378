// Wavefront OBJ (+ MTL + images) into a glTF-Transform Document, so an OBJ goes through the same
// material and UV code as a glTF: one primitive per `usemtl` material, `Kd` as the base-colour
// factor and `map_Kd` (any number of texture pages) as its texture, OBJ's bottom-left v flipped.
import { Document, type Material } from '@gltf-transform/core';
import { srgbToLinear } from '../colour';
import { InitError } from './initError';
import type { ReadFile } from './readFile';

interface MtlEntry {
  kd: [number, number, number];
  mapKd?: string;
  dissolve: number;
}

const MIME: Record<string, string> = { '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp' };

/** `map_Kd [-options args] file`: the file is what follows the options (it may contain spaces). */
function mapFileOf(rest: string[]): string {
  const argCount: Record<string, number> = { '-o': 3, '-s': 3, '-t': 3, '-mm': 2, '-bm': 1, '-boost': 1, '-blendu': 1, '-blendv': 1, '-clamp': 1, '-texres': 1, '-imfchan': 1, '-cc': 1 };
  let i = 0;
  while (i < rest.length && rest[i].startsWith('-') && rest[i] in argCount) {
    i += 1;
    // -o/-s/-t take 1..3 numbers
    let n = 0;
    while (n < argCount[rest[i - 1]] && i < rest.length && /^[-+]?[\d.]/.test(rest[i])) { i++; n++; }
  }
  return rest.slice(i).join(' ');
}

export function parseMtl(text: string, file: string): Map<string, MtlEntry> {
  const out = new Map<string, MtlEntry>();
  let cur: MtlEntry | undefined;
  text.split(/\r?\n/).forEach((raw, lineNo) => {
    const line = raw.trim();
    if (!line || line.startsWith('#')) return;
    const [key, ...rest] = line.split(/\s+/);
    const k = key.toLowerCase();
    if (k === 'newmtl') {
      cur = { kd: [1, 1, 1], dissolve: 1 };
      out.set(rest.join(' '), cur);
    } else if (!cur) return;
    else if (k === 'kd') {
      const v = rest.slice(0, 3).map(Number);
      if (v.length < 3 || v.some((x) => !Number.isFinite(x))) throw new InitError(`${file}:${lineNo + 1}: Kd needs three numbers, got "${rest.join(' ')}"`);
      cur.kd = [v[0], v[1], v[2]];
    } else if (k === 'map_kd') cur.mapKd = mapFileOf(rest);
    else if (k === 'd') cur.dissolve = Number(rest[0]);
  });
  return out;
}

const extOf = (p: string): string => /\.[^./\\]*$/.exec(p)?.[0].toLowerCase() ?? '';

/** Parses `text` (the .obj called `path`) and the .mtl files and images it names, read through `read` (paths relative to its folder). */
export async function readObj(path: string, text: string, read: ReadFile): Promise<Document> {
  const pos: number[] = [];
  const tex: number[] = [];
  const nor: number[] = [];
  // Per material: flattened corners as [vIndex, vtIndex, vnIndex] triples (0-based, -1 absent).
  const groups = new Map<string, number[]>();
  const mtlFiles: string[] = [];
  let current = groups.get('') ?? [];
  groups.set('', current);
  const lines = text.split(/\r?\n/);
  const ref = (s: string, count: number, lineNo: number, what: string): number => {
    if (s === undefined || s === '') return -1;
    const n = Number(s);
    if (!Number.isInteger(n) || n === 0) throw new InitError(`${path}:${lineNo}: bad ${what} index "${s}"`);
    const i = n > 0 ? n - 1 : count + n;
    if (i < 0 || i >= count) throw new InitError(`${path}:${lineNo}: ${what} index ${n} is out of range (${count} defined so far)`);
    return i;
  };
  for (let ln = 0; ln < lines.length; ln++) {
    const line = lines[ln].trim();
    if (!line || line[0] === '#') continue;
    const parts = line.split(/\s+/);
    switch (parts[0]) {
      case 'v': pos.push(+parts[1], +parts[2], +parts[3]); break;
      case 'vt': tex.push(+parts[1], parts[2] === undefined ? 0 : +parts[2]); break;
      case 'vn': nor.push(+parts[1], +parts[2], +parts[3]); break;
      case 'usemtl': {
        const name = parts.slice(1).join(' ');
        current = groups.get(name) ?? [];
        groups.set(name, current);
        break;
      }
      case 'mtllib': mtlFiles.push(parts.slice(1).join(' ')); break;
      case 'f': {
        const corners = parts.slice(1).map((c) => {
          const [v, t, n] = c.split('/');
          return [ref(v, pos.length / 3, ln + 1, 'vertex'), ref(t, tex.length / 2, ln + 1, 'texture'), ref(n, nor.length / 3, ln + 1, 'normal')];
        });
        if (corners.length < 3) throw new InitError(`${path}:${ln + 1}: a face needs at least 3 corners`);
        for (let k = 1; k + 1 < corners.length; k++) current.push(...corners[0], ...corners[k], ...corners[k + 1]); // fan
        break;
      }
      default: break;
    }
  }
  const materials = new Map<string, MtlEntry>();
  for (const m of mtlFiles) {
    const bytes = await read(m);
    if (!bytes) throw new InitError(`${path}: mtllib ${m} is missing`);
    for (const [k, v] of parseMtl(new TextDecoder().decode(bytes), m)) materials.set(k, v);
  }

  const doc = new Document();
  const buffer = doc.createBuffer();
  const mesh = doc.createMesh('obj');
  doc.createScene().addChild(doc.createNode('obj').setMesh(mesh));
  const textures = new Map<string, ReturnType<Document['createTexture']>>();
  for (const [name, corners] of groups) {
    if (corners.length === 0) continue;
    const key = new Map<string, number>();
    const P: number[] = [], T: number[] = [], N: number[] = [], I: number[] = [];
    const hasT = corners[1] >= 0, hasN = corners[2] >= 0;
    for (let c = 0; c < corners.length; c += 3) {
      const id = `${corners[c]}/${corners[c + 1]}/${corners[c + 2]}`;
      let idx = key.get(id);
      if (idx === undefined) {
        idx = P.length / 3;
        key.set(id, idx);
        const v = corners[c], t = corners[c + 1], n = corners[c + 2];
        P.push(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
        if (hasT) T.push(t >= 0 ? tex[2 * t] : 0, t >= 0 ? 1 - tex[2 * t + 1] : 0);
        if (hasN) N.push(n >= 0 ? nor[3 * n] : 0, n >= 0 ? nor[3 * n + 1] : 0, n >= 0 ? nor[3 * n + 2] : 1);
      }
      I.push(idx);
    }
    const prim = doc.createPrimitive()
      .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(P)).setBuffer(buffer))
      .setIndices(doc.createAccessor().setType('SCALAR').setArray(new Uint32Array(I)).setBuffer(buffer));
    if (hasT) prim.setAttribute('TEXCOORD_0', doc.createAccessor().setType('VEC2').setArray(new Float32Array(T)).setBuffer(buffer));
    if (hasN) prim.setAttribute('NORMAL', doc.createAccessor().setType('VEC3').setArray(new Float32Array(N)).setBuffer(buffer));
    const mtl = materials.get(name);
    // An OBJ's material is a matte dielectric (MTL's diffuse colour, as a scan exports it): glTF's
    // defaults (metallicFactor 1, roughnessFactor 1) would make it a metal, drawn without diffuse
    // where the model's own material renders.
    const mat: Material = doc.createMaterial(name || 'default').setMetallicFactor(0).setRoughnessFactor(1);
    if (mtl) {
      // Kd is an sRGB colour (as three.js's MTLLoader reads it); glTF factors are linear.
      mat.setBaseColorFactor([srgbToLinear(mtl.kd[0]), srgbToLinear(mtl.kd[1]), srgbToLinear(mtl.kd[2]), 1]);
      if (mtl.mapKd) {
        let t = textures.get(mtl.mapKd);
        if (!t) {
          const image = await read(mtl.mapKd);
          if (!image) throw new InitError(`${path}: material "${name}" names map_Kd ${mtl.mapKd}, which is missing`);
          t = doc.createTexture(mtl.mapKd).setImage(image).setMimeType(MIME[extOf(mtl.mapKd)] ?? 'image/png').setURI(mtl.mapKd);
          textures.set(mtl.mapKd, t);
        }
        mat.setBaseColorTexture(t);
      }
    }
    prim.setMaterial(mat);
    mesh.addPrimitive(prim);
  }
  if (mesh.listPrimitives().length === 0) throw new InitError(`${path}: has no faces`);
  return doc;
}
