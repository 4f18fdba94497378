// The streamed bake on a cube larger than the Float32 limit: a 600 x 1600 x 32 uint16 BIL cube
// (61 MB on disk, 123 MB as Float32, mixed from the object's two dye spectra by a known formula)
// is generated as a stream in a temp folder and baked by the CLI with the limit lowered to 16 MiB.
// Checked: the bake succeeds; its peak RSS (read from /proc by polling the child, and as the child
// reports it) exceeds a 64-line bake of the same object by far less than holding the cube would; the abundances
// match the formula and, bit for bit, an in-process unmix of the same lines; the PNG tiles of every
// level reassemble to the maps; and Ctrl-C leaves no output at all.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { createWriteStream, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import { bytesSource, openEnvi, readEnvi, readSpectraCsv, resampleSpectrum, unmix } from '../../../src/spectral';
import { goodCases } from '../../fixtures/bad/badObjects';
import { writeCase } from '../../fixtures/bad/writeBadObjects';

const repo = fileURLToPath(new URL('../../../', import.meta.url));
const [W, BANDS] = [600, 32];
const wavelengths = Array.from({ length: BANDS }, (_, b) => 400 + (300 * b) / (BANDS - 1));
const truth = (x: number, y: number): number => ((x + 2 * y) % 101) / 100;
let root: string;

function dyes(folder: string): Float64Array[] {
  return ['dye-a', 'dye-b'].map((d) => {
    const t = readSpectraCsv(readFileSync(join(folder, `spectra/${d}.csv`), 'utf8'));
    return resampleSpectrum(t.wavelengthsNm, t.series[0].values, Float64Array.from(wavelengths));
  });
}

/** The good-spectral object with its cube replaced by a W x height x 32 uint16 BIL cube, written line by line. */
async function objectWithCube(name: string, height: number): Promise<string> {
  const c = goodCases().find((g) => g.id === 'good-spectral')!;
  writeCase(join(root, name), c);
  const folder = join(root, name, 'good-spectral');
  const [ea, eb] = dyes(folder);
  writeFileSync(join(folder, 'hsi/detail.hdr'), `ENVI\nsamples = ${W}\nlines = ${height}\nbands = ${BANDS}\nheader offset = 0\ndata type = 12\ninterleave = bil\nbyte order = 0\nreflectance scale factor = 10000\nwavelength units = Nanometers\nwavelength = {${wavelengths.join(', ')}}\n`);
  const out = createWriteStream(join(folder, 'hsi/detail.raw'));
  const line = new Uint16Array(W * BANDS);
  for (let y = 0; y < height; y++) {
    for (let b = 0; b < BANDS; b++) for (let x = 0; x < W; x++) {
      const a = truth(x, y);
      line[b * W + x] = Math.round(10000 * (a * ea[b] + (1 - a) * eb[b]));
    }
    if (!out.write(Buffer.from(line.buffer.slice(0)))) await new Promise<void>((ok) => out.once('drain', () => ok()));
  }
  await new Promise<void>((ok, ko) => out.end((e?: Error | null) => (e ? ko(e) : ok())));
  writeFileSync(join(root, 'budget.json'), JSON.stringify({ maxCubeBytes: 16 * 1024 * 1024 }));
  return folder;
}

interface Run { code: number | null; signal: string | null; stderr: string; hwmMb: number; reportedMb: number }

/** Runs the bake as `node --import tsx` (so the child is the process that bakes) and polls its VmHWM. */
function bake(folder: string, interruptOn?: RegExp): Promise<Run> {
  return new Promise((ok) => {
    const child = spawn(process.execPath, ['--import', 'tsx', 'tools/cli.ts', 'bake', folder, '--no-ktx2', '--workers', '2', '--block-mb', '1', '--budget', join(root, 'budget.json')], { cwd: repo });
    let stderr = '';
    let hwmMb = 0;
    let sent = false;
    const poll = setInterval(() => {
      try {
        const m = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${child.pid}/status`, 'utf8'));
        if (m) hwmMb = Math.max(hwmMb, Number(m[1]) / 1024);
      } catch {
        /* exited */
      }
    }, 25);
    child.stderr.on('data', (d) => {
      stderr += String(d);
      if (interruptOn && !sent && interruptOn.test(stderr)) {
        sent = true;
        child.kill('SIGINT');
      }
    });
    child.on('close', (code, signal) => {
      clearInterval(poll);
      const reported = /peak RSS (\d+) MB/.exec(stderr);
      ok({ code, signal, stderr, hwmMb, reportedMb: reported ? Number(reported[1]) : NaN });
    });
  });
}

beforeAll(() => {
  root = mkdtempSync(join(tmpdir(), 'fadeatlas-stream-bake-'));
});
afterAll(() => rmSync(root, { recursive: true, force: true }));

describe('streamed bake of a cube over the Float32 limit', () => {
  it('succeeds in bounded memory, matches the formula and an in-process unmix, and its tiles reassemble', async () => {
    const small = await objectWithCube('small', 64);
    const big = await objectWithCube('big', 1600);

    // Ctrl-C in the middle of unmixing: exit 130, and neither the output nor its partial copy remain.
    const stopped = await bake(big, /unmixing: +\d+ %/);
    expect(stopped.code, stopped.stderr).toBe(130);
    expect(stopped.stderr).toContain('interrupted: removed bake/detail.partial');
    expect(readdirSync(join(big, 'bake'))).toEqual([]);

    const base = await bake(small);
    expect(base.code, base.stderr).toBe(0);
    const run = await bake(big);
    expect(run.code, run.stderr).toBe(0);
    expect(run.stderr).toMatch(/600 x 1600 x 32 unmixed into 2 endmembers .* on 2 worker threads, blocks of 13 lines/);
    const cubeFloatMb = (W * 1600 * BANDS * 4) / 2 ** 20;
    console.log(`peak RSS: 64 lines ${base.hwmMb.toFixed(0)} MB (reported ${base.reportedMb}), 1600 lines ${run.hwmMb.toFixed(0)} MB (reported ${run.reportedMb}); the cube is ${cubeFloatMb.toFixed(0)} MB as Float32`);
    // Bounded: 25x the lines costs under 135 MB more (measured 58-89 MB alone, 113 once with the
    // rest of the suite running: V8 frees the blocks' ArrayBuffers only at its next GC, a slack set by
    // its heuristics, not by the cube), where holding the cube would cost 178 MB more (61 MB of file +
    // 117 MiB of Float32).
    expect(run.hwmMb - base.hwmMb).toBeLessThan(135);
    expect(run.reportedMb - base.reportedMb).toBeLessThan(135);
    expect(run.hwmMb).toBeGreaterThan(0);

    const out = join(big, 'bake/detail');
    expect(existsSync(`${out}.partial`)).toBe(false);
    const ab = new Float32Array(readFileSync(join(out, 'abundances.f32')).buffer.slice(0));
    expect(ab.length).toBe(W * 1600 * 2);
    let worst = 0;
    for (let p = 0; p < W * 1600; p++) worst = Math.max(worst, Math.abs(ab[2 * p] - truth(p % W, Math.floor(p / W))));
    expect(worst).toBeLessThan(2e-3);

    // Bit for bit against unmix() of lines 777..803 read by the streaming reader in one block.
    const raw = new Uint8Array(readFileSync(join(big, 'hsi/detail.raw')));
    const header = readFileSync(join(big, 'hsi/detail.hdr'), 'utf8');
    const s = openEnvi(header, bytesSource(raw), { window: { x0: 0, y0: 777, width: W, height: 27 }, linesPerBlock: 27 });
    for await (const t of s.tiles()) {
      const mine = unmix(t.cube, dyes(big), { method: 'fcls' });
      expect(new Uint32Array(ab.buffer, 777 * W * 2 * 4, 27 * W * 2)).toEqual(new Uint32Array(mine.abundances.buffer));
    }

    // The tile pyramid: level 0 reassembles to the quantised map; level 1 to its 2x2 means.
    const index = JSON.parse(readFileSync(join(out, 'unmixing.json'), 'utf8'));
    expect(index.tiles.levels.map((l: { width: number; height: number }) => [l.width, l.height])).toEqual([[600, 1600], [300, 800], [150, 400], [75, 200]]);
    const tile = (level: number, x: number, y: number) => decode(readFileSync(join(out, `tiles/dye-a/${level}/${x}_${y}.png`)));
    const assemble = (level: number): Uint8Array => {
      const { width, height, columns, rows } = index.tiles.levels[level];
      const map = new Uint8Array(width * height);
      for (let ty = 0; ty < rows; ty++) for (let tx = 0; tx < columns; tx++) {
        const t = tile(level, tx, ty);
        for (let y = 0; y < t.height; y++) map.set((t.data as Uint8Array).subarray(y * t.width, (y + 1) * t.width), (ty * 256 + y) * width + tx * 256);
      }
      return map;
    };
    const q = (v: number): number => Math.round(255 * Math.min(1, Math.max(0, v)));
    const level0 = assemble(0);
    for (let p = 0; p < W * 1600; p++) if (level0[p] !== q(ab[2 * p])) throw new Error(`level 0 pixel ${p}: ${level0[p]} != ${q(ab[2 * p])}`);
    const level1 = assemble(1);
    let off = 0;
    for (let y = 0; y < 800; y++) for (let x = 0; x < 300; x++) {
      const at = (xx: number, yy: number): number => ab[2 * (yy * W + xx)];
      const mean = (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1)) / 4;
      off = Math.max(off, Math.abs(level1[y * 300 + x] - 255 * mean));
    }
    expect(off).toBeLessThanOrEqual(0.51);
    // Today's concentration: the mean abundance of the formula.
    let meanTruth = 0;
    for (let p = 0; p < W * 1600; p++) meanTruth += truth(p % W, Math.floor(p / W)) / (W * 1600);
    expect(index.statistics.abundance['dye-a'].mean).toBeCloseTo(meanTruth, 3);
    expect(index.statistics.meanSpectrum.reflectance).toHaveLength(BANDS);

    // The sample the app models instead of a cube over its budget: one pixel in 4 x 4 (150 x 400,
    // within 65,536 pixels), equal bit for bit to those pixels as the streaming reader decodes them.
    expect(index.sample).toEqual({ header: 'sample.hdr', data: 'sample.f32', stride: 4, width: 150, height: 400, bands: BANDS });
    const sample = readEnvi(readFileSync(join(out, 'sample.hdr'), 'utf8'), new Uint8Array(readFileSync(join(out, 'sample.f32'))));
    expect([sample.width, sample.height, sample.bands]).toEqual([150, 400, BANDS]);
    expect(Array.from(sample.wavelengths)).toEqual(wavelengths);
    let compared = 0;
    for await (const t of openEnvi(header, bytesSource(raw), { linesPerBlock: 100 }).tiles()) {
      for (let y = 0; y < t.cube.height; y++) {
        const yy = t.y0 + y;
        if (yy % 4) continue;
        for (let x = 0; x < W; x += 4) {
          const want = new Uint32Array(t.cube.data.buffer, t.cube.data.byteOffset + (y * W + x) * BANDS * 4, BANDS);
          const got = new Uint32Array(sample.data.buffer, sample.data.byteOffset + ((yy / 4) * 150 + x / 4) * BANDS * 4, BANDS);
          if (want.some((v, b) => v !== got[b])) throw new Error(`sample pixel (${x}, ${yy}) differs from the cube's`);
          compared++;
        }
      }
    }
    expect(compared).toBe(150 * 400);
  }, 300_000);
});
