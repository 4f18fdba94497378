// The curator's ZIP writer against two independent readers: Info-ZIP's `unzip -t` (CRCs, headers)
// and `unzip -p` (the bytes back), and a central-directory walk here with the CRC from Node's zlib.
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { crc32 as zlibCrc32 } from 'node:zlib';
import { zipStore, crc32 } from '../../../src/dataset';

const UNZIP = '/usr/bin/unzip';

function randomBytes(n: number, seed: number): Uint8Array {
  const out = new Uint8Array(n);
  let x = seed >>> 0;
  for (let i = 0; i < n; i++) {
    x ^= x << 13; x ^= x >>> 17; x ^= x << 5;
    out[i] = x & 0xff;
  }
  return out;
}

/** Walks the end record and the central directory; returns each entry's name, sizes, CRC and bytes (stored). */
function readZip(zip: Uint8Array): { name: string; crc: number; bytes: Uint8Array }[] {
  const v = new DataView(zip.buffer, zip.byteOffset, zip.byteLength);
  const eocd = zip.length - 22;
  expect(v.getUint32(eocd, true)).toBe(0x06054b50);
  const count = v.getUint16(eocd + 10, true);
  let at = v.getUint32(eocd + 16, true);
  const out = [];
  for (let i = 0; i < count; i++) {
    expect(v.getUint32(at, true)).toBe(0x02014b50);
    const method = v.getUint16(at + 10, true);
    const crc = v.getUint32(at + 16, true);
    const size = v.getUint32(at + 20, true);
    const nameLen = v.getUint16(at + 28, true);
    const extraLen = v.getUint16(at + 30, true);
    const commentLen = v.getUint16(at + 32, true);
    const local = v.getUint32(at + 42, true);
    const name = new TextDecoder().decode(zip.subarray(at + 46, at + 46 + nameLen));
    expect(method).toBe(0);
    expect(v.getUint32(local, true)).toBe(0x04034b50);
    const dataAt = local + 30 + v.getUint16(local + 26, true) + v.getUint16(local + 28, true);
    out.push({ name, crc, bytes: zip.subarray(dataAt, dataAt + size) });
    at += 46 + nameLen + extraLen + commentLen;
  }
  return out;
}

describe('zipStore', () => {
  const entries = [
    { path: 'object.json', bytes: new TextEncoder().encode('{"format":"fadeatlas/1"}\n') },
    { path: 'atlas.png', bytes: randomBytes(70_001, 7) },
    { path: 'bake/detail/ü tile.bin', bytes: randomBytes(3, 9) },
    { path: 'empty.txt', bytes: new Uint8Array(0) },
  ];

  it('CRC-32 matches zlib\'s on random data and the check value of "123456789"', () => {
    expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
    for (const n of [0, 1, 1000, 65_537]) {
      const b = randomBytes(n, n + 1);
      expect(crc32(b)).toBe(zlibCrc32(b));
    }
  });

  it('writes an archive whose central directory gives back every entry, byte for byte, with zlib\'s CRC', () => {
    const zip = zipStore(entries);
    const read = readZip(zip);
    expect(read.map((e) => e.name)).toEqual(entries.map((e) => e.path));
    read.forEach((e, i) => {
      expect(Buffer.from(e.bytes).equals(Buffer.from(entries[i].bytes))).toBe(true);
      expect(e.crc).toBe(zlibCrc32(entries[i].bytes));
    });
  });

  it('passes Info-ZIP unzip -t and unzips to the same bytes', () => {
    expect(existsSync(UNZIP), `${UNZIP} is needed for this test (apt-get install unzip)`).toBe(true);
    const dir = mkdtempSync(join(tmpdir(), 'fadeatlas-zip-'));
    const file = join(dir, 'object.zip');
    writeFileSync(file, zipStore(entries));
    const tested = execFileSync(UNZIP, ['-t', file], { encoding: 'utf8' });
    expect(tested).toMatch(/No errors detected/);
    for (const e of entries) {
      const back = execFileSync(UNZIP, ['-p', file, e.path]);
      expect(Buffer.compare(back, Buffer.from(e.bytes))).toBe(0);
    }
  });

  it('refuses unsafe and duplicate paths', () => {
    expect(() => zipStore([{ path: '../x', bytes: new Uint8Array(1) }])).toThrow(/relative path/);
    expect(() => zipStore([{ path: '/x', bytes: new Uint8Array(1) }])).toThrow(/relative path/);
    expect(() => zipStore([{ path: 'a', bytes: new Uint8Array(1) }, { path: 'a', bytes: new Uint8Array(1) }])).toThrow(/twice/);
  });
});
