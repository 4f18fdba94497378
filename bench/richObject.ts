// The rich world's kimono as the app reads it (its object.json's spectral part, CSV texts and ENVI
// detail), built in memory for the benchmarks: tools/demo/richWorld.ts writes the same files.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readEnvi } from '../src/spectral';
import type { HyperCube } from '../src/spectral/hyperCube';
import { buildRichObject, kimonoRichSpec, RICH_PIXEL_MM, RichWorld, writeRichObject } from '../tools/demo/richWorld';

export function richObjectTexts(): { manifest: unknown; texts: Record<string, string>; header: string; cubeBytes: Uint8Array } {
  const dir = mkdtempSync(join(tmpdir(), 'fadeatlas-bench-rich-'));
  try {
    writeRichObject(buildRichObject(new RichWorld(kimonoRichSpec()), RICH_PIXEL_MM), dir);
    const manifest = JSON.parse(readFileSync(join(dir, 'spectral.json'), 'utf8'));
    const texts: Record<string, string> = {};
    for (const s of manifest.spectra) {
      texts[s.path] = readFileSync(join(dir, s.path), 'utf8');
      for (const d of s.dyes) texts[d.path] = readFileSync(join(dir, d.path), 'utf8');
    }
    return { manifest, texts, header: readFileSync(join(dir, 'hsi/detail.hdr'), 'utf8'), cubeBytes: new Uint8Array(readFileSync(join(dir, 'hsi/detail.raw'))) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

export function parseRichCube(header: string, bytes: Uint8Array): HyperCube {
  return readEnvi(header, bytes);
}
