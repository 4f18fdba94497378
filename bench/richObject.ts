// The rich world's kimono as the app reads it (its object.json's spectral part, CSV texts and ENVI
// detail) for the benchmarks: written to a temporary folder by tools/demo/richWorld.ts and read back.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildRichObject, kimonoRichSpec, readRichObject, RICH_PIXEL_MM, RichWorld, writeRichObject, type RichObjectFiles } from '../tools/demo/richWorld';

export function richKimonoFiles(): RichObjectFiles {
  const dir = mkdtempSync(join(tmpdir(), 'fadeatlas-bench-rich-'));
  try {
    writeRichObject(buildRichObject(new RichWorld(kimonoRichSpec()), RICH_PIXEL_MM), dir);
    return readRichObject(dir);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
