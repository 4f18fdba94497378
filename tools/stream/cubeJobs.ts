// Opens an object's hyperspectral detail for the streamed bake: an ENVI data file or a TIFF read
// through a file handle in blocks of lines, never whole. ENVI blocks leave as raw bytes (the worker
// threads decode them); TIFF blocks are decoded here by geotiff.js. A header whose size disagrees
// with the file is refused before any block is read, naming the manifest field.
import type { FileHandle } from 'node:fs/promises';
import { type HyperspectralSpec, type ObjectManifest, type ResourceBudget } from '../../src/dataset';
import { openEnvi, openTiff, parseEnviHeader, type ByteSource, type EnviHeader } from '../../src/spectral';
import type { ObjectFolder } from '../objectFolder';

/** A ByteSource over a Node file handle: positional reads into fresh buffers. */
export function fileSource(handle: FileHandle, size: number): ByteSource {
  return {
    size,
    async read(offset, length) {
      const out = new Uint8Array(length);
      let at = 0;
      while (at < length) {
        const { bytesRead } = await handle.read(out, at, length - at, offset + at);
        if (bytesRead === 0) throw new Error(`the file ended at ${offset + at} bytes while ${offset + length} were expected: it changed while being read`);
        at += bytesRead;
      }
      return out;
    },
  };
}

export interface BakeBlock {
  y0: number;
  lines: number;
  /** Raw ENVI chunks, or null with `data` decoded. */
  chunks: Uint8Array[] | null;
  data: Float32Array | null;
}

export interface BakeCube {
  width: number;
  height: number;
  bands: number;
  wavelengths: Float64Array;
  /** For ENVI, so the threads can decode raw blocks. */
  header: EnviHeader | null;
  linesPerBlock: number;
  blocks(): AsyncGenerator<BakeBlock>;
  close(): Promise<void>;
}

function fieldError(field: string, file: string, e: unknown): Error {
  return new Error(`${field}: ${JSON.stringify(file)}: ${(e as Error).message}`);
}

/**
 * The detail `index` of the manifest, opened for streaming in blocks of about `blockBytes` of
 * Float32. The whole-cube budget (maxCubeBytes) does not apply: memory is one block per thread;
 * one line (or one TIFF strip row) must still fit it.
 */
export async function openBakeCube(access: ObjectFolder, manifest: ObjectManifest, index: number, budget: Readonly<ResourceBudget>, blockBytes: number): Promise<BakeCube> {
  const entry: HyperspectralSpec = manifest.hyperspectral![index];
  const at = `hyperspectral[${index}]`;
  if (entry.tiff !== undefined) {
    const { handle, size } = await access.openRead(entry.tiff, `${at}.tiff`);
    try {
      const s = await openTiff(fileSource(handle, size), { blockBytes, maxBlockBytes: budget.maxCubeBytes, maxCubeBytes: budget.maxCubeBytes });
      return {
        width: s.width, height: s.height, bands: s.bands, wavelengths: s.wavelengths, header: null, linesPerBlock: s.linesPerBlock,
        async *blocks() {
          try {
            for await (const t of s.tiles()) yield { y0: t.y0, lines: t.cube.height, chunks: null, data: t.cube.data };
          } catch (e) {
            throw fieldError(`${at}.tiff`, entry.tiff!, e);
          }
        },
        close: () => handle.close(),
      };
    } catch (e) {
      await handle.close();
      throw fieldError(`${at}.tiff`, entry.tiff, e);
    }
  }
  const headerField = `${at}.header`;
  const headerText = new TextDecoder('utf-8', { fatal: true }).decode(await access.read(entry.header!, headerField));
  const { handle, size } = await access.openRead(entry.data!, `${at}.data`);
  try {
    const header = parseEnviHeader(headerText);
    const s = openEnvi(header, fileSource(handle, size), { blockBytes, maxBlockBytes: budget.maxCubeBytes });
    return {
      width: s.width, height: s.height, bands: s.bands, wavelengths: s.wavelengths, header, linesPerBlock: s.linesPerBlock,
      async *blocks() {
        for (const b of s.blocks()) yield { y0: b.y0, lines: b.lines, chunks: await s.readBlock(b), data: null };
      },
      close: () => handle.close(),
    };
  } catch (e) {
    await handle.close();
    throw fieldError(headerField, entry.header!, e);
  }
}
