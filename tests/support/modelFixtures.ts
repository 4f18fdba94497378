// Small generated models for the init and bake tests: a solid or patterned PNG, a quad in UV space,
// a one-mesh document and its GLB. Shared by tests/unit/init/fixtures.test.ts and tests/unit/cli/bakeRaw.test.ts.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { KHRTextureTransform } from '@gltf-transform/extensions';
import { encode } from 'fast-png';

export function solidPng(w: number, h: number, rgb: (x: number, y: number) => [number, number, number]): Uint8Array {
  const data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const c = rgb(x, y);
    data.set([c[0], c[1], c[2], 255], 4 * (y * w + x));
  }
  return encode({ width: w, height: h, data, channels: 4, depth: 8 });
}

/** A quad in UV [u0, u1] x [v0, v1] (a second UV set optional), flat in z = 0. */
export function quad(doc: Document, u0: number, u1: number, v0: number, v1: number, uv1?: number[]) {
  const buf = doc.getRoot().listBuffers()[0] ?? doc.createBuffer();
  const p = doc.createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setBuffer(buf).setArray(new Float32Array([u0, -v0, 0, u1, -v0, 0, u1, -v1, 0, u0, -v1, 0])))
    .setAttribute('TEXCOORD_0', doc.createAccessor().setType('VEC2').setBuffer(buf).setArray(new Float32Array([u0, v0, u1, v0, u1, v1, u0, v1])))
    .setIndices(doc.createAccessor().setType('SCALAR').setBuffer(buf).setArray(new Uint32Array([0, 1, 2, 0, 2, 3])));
  if (uv1) p.setAttribute('TEXCOORD_1', doc.createAccessor().setType('VEC2').setBuffer(buf).setArray(new Float32Array(uv1)));
  return p;
}

export function newDoc(): { doc: Document; mesh: ReturnType<Document['createMesh']> } {
  const doc = new Document();
  doc.createBuffer();
  const mesh = doc.createMesh('m');
  doc.createScene().addChild(doc.createNode('n').setMesh(mesh));
  return { doc, mesh };
}

export async function writeGlb(doc: Document, dir: string, name = 'model.glb'): Promise<string> {
  const path = join(dir, name);
  writeFileSync(path, await new NodeIO().registerExtensions([KHRTextureTransform]).writeBinary(doc));
  return path;
}

/**
 * A quad over all of UV space whose texture is red on its left half and blue on its right, with a
 * required KHR_texture_transform (offset 0.5, scale 0.5) that shows only the blue half: red on the
 * surface means the transform was ignored.
 */
export function addTransformedRedBlue(doc: Document, mesh: ReturnType<Document['createMesh']>): void {
  const tt = doc.createExtension(KHRTextureTransform).setRequired(true);
  const tex = doc.createTexture('rb').setImage(solidPng(64, 4, (x) => (x < 32 ? [220, 20, 20] : [20, 20, 220]))).setMimeType('image/png');
  const m = doc.createMaterial('t').setMetallicFactor(0).setRoughnessFactor(1).setBaseColorTexture(tex);
  m.getBaseColorTextureInfo()!.setExtension('KHR_texture_transform', tt.createTransform().setOffset([0.5, 0]).setScale([0.5, 1]));
  mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(m));
}
