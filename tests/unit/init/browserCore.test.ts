// The browser's init (src/init's core with the init worker's WebIO and image decoder,
// src/workers/initIo.ts and initImages.ts) against the CLI's (the same core with NodeIO, the file
// system and sharp), on the Khronos SheenChair as exported (.gltf, external .bin, PNGs with "./"
// URIs, a tiled TEXCOORD_0 and a 0..1 TEXCOORD_1): the same object.json, atlas, model and labels.
import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import { initCore, InitError, type InitCoreOptions } from '../../../src/init';
import { decodeImageInBrowser } from '../../../src/workers/initImages';
import { initIo } from '../../../src/workers/initIo';
import { runInit } from '../../../tools/init';
import { rulesOf } from '../../../tools/cli';
import { segmentRegions } from '../../../src/segmentation';
import { rgba8OfPng } from '../../../tools/pngRgba';

const chair = fileURLToPath(new URL('../../e2e/fixtures/khronos-sheenchair/', import.meta.url));
const options: InitCoreOptions = { atlasSize: 256, fugitive: [], gutterPx: 2, seed: 1 };

function droppedFiles(dir: string): Map<string, Uint8Array> {
  return new Map(readdirSync(dir).map((n) => [n, new Uint8Array(readFileSync(join(dir, n)))]));
}

function labelsOf(manifestJson: Uint8Array, atlasPng: Uint8Array): Uint8Array {
  const png = decode(atlasPng);
  return segmentRegions(rgba8OfPng(png)!, png.width, png.height, rulesOf(JSON.parse(new TextDecoder().decode(manifestJson))));
}

describe('init in the browser gives what the CLI gives', () => {
  it('SheenChair.gltf: object.json, atlas.png, model.glb and the labels of its rules are identical', async () => {
    const files = droppedFiles(chair);
    const bytes = files.get('SheenChair.gltf')!;
    const lines: string[] = [];
    const web = await initCore(
      { name: 'SheenChair.gltf', bytes, read: async (p) => files.get(p) ?? null },
      options,
      { io: await initIo(bytes, 'http://127.0.0.1:9/decoders/'), decodeImage: decodeImageInBrowser },
      (l) => lines.push(l),
    );
    const out = mkdtempSync(join(tmpdir(), 'fadeatlas-browsercore-'));
    const cli = await runInit(join(chair, 'SheenChair.gltf'), { ...options, out });
    expect(web.uvSet).toBe(1);
    expect(web.proposal.regions.length).toBeGreaterThanOrEqual(2);
    for (const name of ['object.json', 'atlas.png', 'model.glb']) {
      const disk = new Uint8Array(readFileSync(join(out, name)));
      expect(Buffer.compare(Buffer.from(web.files.get(name)!), Buffer.from(disk)), name).toBe(0);
    }
    const webLabels = labelsOf(web.files.get('object.json')!, web.files.get('atlas.png')!);
    const cliLabels = labelsOf(new Uint8Array(readFileSync(join(out, 'object.json'))), new Uint8Array(readFileSync(join(out, 'atlas.png'))));
    expect(Buffer.compare(Buffer.from(webLabels), Buffer.from(cliLabels))).toBe(0);
    const counts = [0, 0, 0];
    for (const l of webLabels) if (l < 3) counts[l]++;
    expect(counts[1]).toBeGreaterThan(0);
    expect(counts[2]).toBeGreaterThan(0);
    expect(web.manifest).toEqual(cli.manifest);
    expect(lines[0]).toMatch(/^read SheenChair\.gltf \(gltf\): 4 primitives/);
  });

  it('names a missing image of a dropped .gltf, and a file that is not a model', async () => {
    const files = droppedFiles(chair);
    files.delete('chair_label.png');
    const bytes = files.get('SheenChair.gltf')!;
    const deps = { io: await initIo(bytes, 'http://127.0.0.1:9/decoders/'), decodeImage: decodeImageInBrowser };
    await expect(initCore({ name: 'SheenChair.gltf', bytes, read: async (p) => files.get(p) ?? null }, options, deps)).rejects.toThrow(/SheenChair\.gltf: images\[\d\]\.uri names chair_label\.png, which is missing/);
    await expect(initCore({ name: 'notes.txt', bytes: new Uint8Array(3), read: async () => null }, options, deps)).rejects.toThrow(InitError);
  });
});
