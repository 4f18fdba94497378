// Deterministic PNG writing through fast-png (pure JS, fixed zlib settings), creating folders.
import { encode } from 'fast-png';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';

export function writePng(path: string, width: number, height: number, channels: 1 | 3 | 4, data: Uint8Array): void {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, encode({ width, height, data, channels, depth: 8 }, { zlib: { level: 6 } }));
}

export function writeFileMkdir(path: string, data: string | Uint8Array): void {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, data);
}
