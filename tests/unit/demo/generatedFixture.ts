// Shared by the demo tests: generates both objects once per test file at the small 'test' scale
// into a temporary folder, and reads back what the tests need.
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { DEMO_SCALES } from '../../../tools/demo/demoScale';
import { generateDemo } from '../../../tools/demo/generateDemo';

export interface Fixture {
  outDir: string;
  truthDir: string;
  seed: number;
}

let cached: Fixture | null = null;

export function testScaleFixture(seed = 4242): Fixture {
  if (cached && cached.seed === seed) return cached;
  const root = mkdtempSync(join(tmpdir(), 'fadeatlas-demo-'));
  const outDir = join(root, 'datasets');
  const truthDir = join(root, 'truth');
  generateDemo({ scale: DEMO_SCALES.test, seed, outDir, truthDir });
  cached = { outDir, truthDir, seed };
  return cached;
}

export function readPng(path: string): { width: number; height: number; channels: number; data: Uint8Array } {
  const img = decode(readFileSync(path));
  return { width: img.width, height: img.height, channels: img.channels, data: img.data as Uint8Array };
}

export function readJson<T>(path: string): T {
  return JSON.parse(readFileSync(path, 'utf8')) as T;
}

export function readFloat32(path: string): Float32Array {
  const b = readFileSync(path);
  return new Float32Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
}

/** Parse one of our spectrum CSVs into wavelengths and named columns. */
export function readCsv(path: string): { wavelengthsNm: number[]; columns: Record<string, number[]> } {
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  const head = lines[0].split(',');
  const columns: Record<string, number[]> = {};
  for (const h of head.slice(1)) columns[h] = [];
  const wavelengthsNm: number[] = [];
  for (const line of lines.slice(1)) {
    const c = line.split(',').map(Number);
    wavelengthsNm.push(c[0]);
    head.slice(1).forEach((h, i) => columns[h].push(c[i + 1]));
  }
  return { wavelengthsNm, columns };
}
