// `npm run demo` (run first by npm start, build and test): regenerates the demo datasets when they
// are missing or stale. Stale = the stamp's hash of the generator's inputs (its own sources, the
// pure modules it uses, the PNG encoder's version, seed and scale) differs, or a listed file is gone.
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { basename, dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { DEMO_SCALES, isDemoScaleName, type DemoScaleName } from './demoScale';
import { DEFAULT_SEED, generateDemo, writeDatasetIndex } from './generateDemo';
import { writeFileMkdir } from './pngFile';
import { spawn } from 'node:child_process';
import { createInterface } from 'node:readline';

/** The generator, and the bake it runs on its output (segmentation, unmixing, KTX2 copies). */
const ENTRIES = ['tools/demo/generateDemo.ts', 'tools/cli.ts'];

/**
 * The generator's and bake's source files: the transitive closure of relative imports from their entries, so the
 * files of src/colour, src/spectral and src/demo-data it really uses count, and their neighbours
 * being edited does not force a regeneration.
 */
export function generatorSources(root: string): string[] {
  const seen = new Set<string>();
  const stack = ENTRIES.map((e) => join(root, e));
  const importRe = /(?:from|import)\s*\(?\s*['"](\.{1,2}\/[^'"]+)['"]/g;
  while (stack.length > 0) {
    const file = stack.pop() as string;
    if (seen.has(file)) continue;
    seen.add(file);
    const text = readFileSync(file, 'utf8');
    for (const m of text.matchAll(importRe)) {
      const base = resolve(dirname(file), m[1]);
      const candidates = [base, `${base}.ts`, join(base, 'index.ts')];
      const hit = candidates.find((c) => existsSync(c) && statSync(c).isFile());
      if (hit) stack.push(hit);
    }
  }
  return [...seen].sort();
}

/** SHA-256 over the generator's inputs: relative paths and contents, in sorted order. */
export function demoInputHash(root: string, scale: DemoScaleName, seed: number): string {
  const h = createHash('sha256');
  h.update(`scale=${scale};seed=${seed};`);
  {
    for (const f of generatorSources(root)) {
      h.update(relative(root, f).split('\\').join('/'));
      h.update('\0');
      h.update(readFileSync(f));
      h.update('\0');
    }
  }
  for (const pkg of ['fast-png', 'ktx2-encoder']) {
    const file = join(root, `node_modules/${pkg}/package.json`);
    if (existsSync(file)) h.update(`${pkg}@${(JSON.parse(readFileSync(file, 'utf8')) as { version: string }).version}`);
  }
  return h.digest('hex');
}

interface Stamp {
  hash: string;
  scale: DemoScaleName;
  seed: number;
  objects: string[];
}

/** Why the output must be regenerated, or null when it is up to date. */
export function staleReason(root: string, outDir: string, truthDir: string, stampPath: string, hash: string): string | null {
  if (!existsSync(stampPath)) return 'no stamp';
  let stamp: Stamp;
  try {
    stamp = JSON.parse(readFileSync(stampPath, 'utf8')) as Stamp;
  } catch {
    return 'unreadable stamp';
  }
  if (stamp.hash !== hash) return 'generator inputs changed';
  for (const id of stamp.objects) {
    const truthFile = join(truthDir, id, 'truth.json');
    if (!existsSync(truthFile)) return `${relative(root, truthFile)} missing`;
    const files = (JSON.parse(readFileSync(truthFile, 'utf8')) as { files: { served: string[]; truth: string[] } }).files;
    for (const f of files.served) if (!existsSync(join(outDir, id, f))) return `${id}/${f} missing`;
    for (const f of files.truth) if (!existsSync(join(truthDir, id, f))) return `truth ${id}/${f} missing`;
  }
  if (!existsSync(join(outDir, 'index.json'))) return 'index.json missing';
  return null;
}

/** `fadeatlas bake <objectJson>` in its own process, its lines prefixed with the object's folder; rejects on failure. */
function bakeInChild(root: string, objectJson: string): Promise<void> {
  const label = `[${basename(dirname(objectJson))}] `;
  return new Promise((resolvePromise, reject) => {
    const child = spawn(process.execPath, [join(root, 'node_modules/tsx/dist/cli.mjs'), join(root, 'tools/cli.ts'), 'bake', objectJson], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
    for (const stream of [child.stdout, child.stderr]) {
      createInterface({ input: stream }).on('line', (line) => process.stderr.write(label + line + '\n'));
    }
    child.on('error', reject);
    child.on('close', (code) => (code === 0 ? resolvePromise() : reject(new Error(`demo: baking ${relative(root, objectJson)} failed (exit ${code})`))));
  });
}

export async function ensureDemo(root: string, scale: DemoScaleName, seed: number, force: boolean): Promise<void> {
  const outDir = join(root, 'public/datasets');
  const truthDir = join(root, 'generated/truth');
  // The stamp lives in the git-ignored generated/ folder, beside the truth.
  const stampPath = join(root, 'generated/demo-stamp.json');
  const t0 = performance.now();
  const hash = demoInputHash(root, scale, seed);
  const reason = force ? 'forced' : staleReason(root, outDir, truthDir, stampPath, hash);
  if (!reason) {
    // Objects dropped into public/datasets by hand are listed even when the demos are current.
    writeDatasetIndex(outDir);
    console.log(`demo: datasets up to date (${scale}, seed ${seed}, inputs ${hash.slice(0, 12)}), checked in ${((performance.now() - t0) / 1000).toFixed(2)} s`);
    return;
  }
  console.log(`demo: generating ${scale} datasets (seed ${seed}): ${reason}`);
  const results = generateDemo({ scale: DEMO_SCALES[scale], seed, outDir, truthDir });
  for (const r of results) console.log(`demo:   ${r.id}: ${r.triangles} triangles, ${r.files} files, ${(r.ms / 1000).toFixed(1)} s`);
  // The demo objects ship baked, as a museum's would: the segmentation atlas, abundance maps and
  // GPU copies come from the same `fadeatlas bake` a curator runs on their own object. The bakes
  // (mostly single-threaded UASTC encoding) run side by side, one process per object.
  await Promise.all(results.map((r) => bakeInChild(root, join(outDir, r.id, 'object.json'))));
  const stamp: Stamp = { hash, scale, seed, objects: results.map((r) => r.id) };
  writeFileMkdir(stampPath, JSON.stringify(stamp, null, 2) + '\n');
  console.log(`demo: done in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const root = fileURLToPath(new URL('../../', import.meta.url));
  const args = process.argv.slice(2);
  const scaleArg = args[args.indexOf('--scale') + 1];
  const seedArg = args[args.indexOf('--seed') + 1];
  const scale: DemoScaleName = args.includes('--scale') && scaleArg && isDemoScaleName(scaleArg) ? scaleArg : 'demo';
  const seed = args.includes('--seed') && seedArg && /^\d+$/.test(seedArg) ? Number(seedArg) : DEFAULT_SEED;
  await ensureDemo(root, scale, seed, args.includes('--force'));
}
