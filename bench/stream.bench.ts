// The streamed bake at full size: a 2048 x 3000 x 128 uint16 BIL cube (1.57 GB, mixed from three
// smooth endmembers with noise) is generated as a stream in the temp folder, then unmixed by the
// bake's own path (openBakeCube + streamUnmix: blocks to worker threads, f32 + tile pyramid +
// statistics written as they come) once with 1 and once with 2 worker threads, each in a child
// process so its peak RSS (VmHWM) is its own. The cube is deleted afterwards.
// Run: npm run bench -- stream   (heavy: about 3 GB of disk traffic; run it once)
import { execFile } from 'node:child_process';
import { createWriteStream, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { type BenchRow } from './row';

const [W, H, B, K] = [2048, 3000, 128, 3];
const wavelengths = Array.from({ length: B }, (_, b) => 400 + (600 * b) / (B - 1));
const endmembers = (): Float64Array[] =>
  Array.from({ length: K }, (_, j) => Float64Array.from(wavelengths, (w) => 0.15 + 0.7 / (1 + Math.exp(-(w - (450 + (450 * j) / K)) / 25))));

async function generate(folder: string): Promise<void> {
  const hdr = `ENVI\nsamples = ${W}\nlines = ${H}\nbands = ${B}\nheader offset = 0\ndata type = 12\ninterleave = bil\nbyte order = 0\nreflectance scale factor = 10000\nwavelength units = Nanometers\nwavelength = {${wavelengths.map((w) => w.toFixed(2)).join(', ')}}\n`;
  await import('node:fs/promises').then((fs) => fs.writeFile(join(folder, 'cube.hdr'), hdr));
  const e = endmembers();
  const out = createWriteStream(join(folder, 'cube.raw'), { highWaterMark: 8 << 20 });
  const LINES = 8;
  const block = new Uint16Array(LINES * B * W);
  const a = new Float64Array(K);
  let seed = 7;
  for (let y0 = 0; y0 < H; y0 += LINES) {
    for (let l = 0; l < LINES; l++) {
      const y = y0 + l;
      for (let x = 0; x < W; x++) {
        a[0] = 0.5 + 0.5 * Math.sin(x / 97 + y / 131);
        a[1] = 0.5 + 0.5 * Math.cos(x / 61 - y / 89);
        a[2] = 0.3;
        const s = a[0] + a[1] + a[2];
        for (let b = 0; b < B; b++) {
          seed = (seed * 1664525 + 1013904223) >>> 0;
          const v = (a[0] * e[0][b] + a[1] * e[1][b] + a[2] * e[2][b]) / s + 0.004 * (seed / 4294967296 - 0.5);
          block[(l * B + b) * W + x] = Math.round(10000 * v);
        }
      }
    }
    if (!out.write(Buffer.from(block.buffer.slice(0)))) await new Promise<void>((ok) => out.once('drain', () => ok()));
  }
  await new Promise<void>((ok, ko) => out.end((err?: Error | null) => (err ? ko(err) : ok())));
}

/** Child: bakes the cube with `workers` threads through the bake's code and prints one JSON line. */
async function child(folder: string, workers: number): Promise<void> {
  const { ObjectFolder } = await import('../tools/objectFolder');
  const { openBakeCube } = await import('../tools/stream/cubeJobs');
  const { streamUnmix } = await import('../tools/stream/streamBake');
  const { DEFAULT_BUDGET } = await import('../src/dataset');
  const { DEFAULT_BAKE_BLOCK_BYTES } = await import('../tools/bakeUnmixing');
  const access = await ObjectFolder.open(folder, DEFAULT_BUDGET.maxDecompressedBytes);
  const manifest = { hyperspectral: [{ id: 'cube', header: 'cube.hdr', data: 'cube.raw', sizeMm: [100, 150] }] } as never;
  const cube = await openBakeCube(access, manifest, 0, DEFAULT_BUDGET, DEFAULT_BAKE_BLOCK_BYTES);
  const s = await streamUnmix(cube, endmembers(), ['a', 'b', 'c'], access, `bake-${workers}`, 'cube', { workers });
  await cube.close();
  const hwm = /VmHWM:\s+(\d+) kB/.exec(readFileSync('/proc/self/status', 'utf8'));
  console.log(JSON.stringify({ ...s, peakRssMb: hwm ? Number(hwm[1]) / 1024 : process.resourceUsage().maxRSS / 1024 }));
}

function runChild(folder: string, workers: number): Promise<{ seconds: number; pixelsPerSecond: number; peakRssMb: number; linesPerBlock: number; inFlight: number }> {
  return new Promise((ok, ko) => {
    execFile(process.execPath, ['--import', 'tsx', import.meta.filename, '--child', folder, String(workers)], { maxBuffer: 1 << 20 }, (error, stdout, stderr) => {
      if (error) return ko(new Error(`${error.message}\n${stderr}`));
      ok(JSON.parse(stdout.trim().split('\n').pop()!));
    });
  });
}

export async function runStreamBench(): Promise<BenchRow[]> {
  const folder = mkdtempSync(join(tmpdir(), 'fadeatlas-stream-bench-'));
  try {
    const t0 = performance.now();
    await generate(folder);
    const genSeconds = (performance.now() - t0) / 1000;
    const rows: BenchRow[] = [];
    for (const workers of [1, 2]) {
      const r = await runChild(folder, workers);
      const note = `2048 x 3000 x 128 uint16 BIL (1.57 GB), k=3, blocks of ${r.linesPerBlock} lines, ${r.inFlight} in flight`;
      rows.push(
        { name: `streamed bake, ${workers} worker thread${workers > 1 ? 's' : ''}: time`, median: r.seconds, unit: 's', runs: 1, note },
        { name: `streamed bake, ${workers} worker thread${workers > 1 ? 's' : ''}: rate`, median: r.pixelsPerSecond, unit: 'px/s', runs: 1 },
        { name: `streamed bake, ${workers} worker thread${workers > 1 ? 's' : ''}: peak RSS`, median: r.peakRssMb, unit: 'MB', runs: 1, note: 'VmHWM of the child process' },
      );
    }
    rows.push({ name: 'streamed bake: generating the cube', median: genSeconds, unit: 's', runs: 1, note: 'written as a stream, deleted after' });
    return rows;
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
}

if (process.argv[2] === '--child') {
  await child(process.argv[3], Number(process.argv[4]));
} else if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  for (const row of await runStreamBench()) console.log(`${row.name.padEnd(44)} ${row.median.toFixed(row.unit === 'px/s' ? 0 : 2).padStart(12)} ${row.unit} ${row.note ?? ''}`);
}
