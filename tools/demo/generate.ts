// CLI of the demo generator: tsx tools/demo/generate.ts [--scale test|demo|paper] [--seed N]
// [--out DIR] [--truth DIR] [--only kimono|dress]. Writes public/datasets/<id>/ (served) and
// generated/truth/<id>/ (never served), then public/datasets/index.json.
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';
import { DEMO_SCALES, isDemoScaleName, type DemoScaleName } from './demoScale';
import { generateDemo, DEFAULT_SEED } from './generateDemo';

export interface CliOptions {
  scale: DemoScaleName;
  seed: number;
  out: string;
  truth: string;
  only?: 'kimono' | 'dress';
}

export function parseArgs(argv: readonly string[], repoRoot: string): CliOptions {
  const o: CliOptions = { scale: 'demo', seed: DEFAULT_SEED, out: resolve(repoRoot, 'public/datasets'), truth: resolve(repoRoot, 'generated/truth') };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const v = argv[i + 1];
    if (a === '--scale' && v !== undefined && isDemoScaleName(v)) o.scale = v;
    else if (a === '--seed' && v !== undefined && /^\d+$/.test(v)) o.seed = Number(v);
    else if (a === '--out' && v !== undefined) o.out = resolve(v);
    else if (a === '--truth' && v !== undefined) o.truth = resolve(v);
    else if (a === '--only' && (v === 'kimono' || v === 'dress')) o.only = v;
    else throw new Error(`generate: bad argument '${a}'${v !== undefined ? ` '${v}'` : ''}; usage: --scale test|demo|paper --seed N --out DIR --truth DIR --only kimono|dress`);
    i++;
  }
  return o;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const root = fileURLToPath(new URL('../../', import.meta.url));
  const o = parseArgs(process.argv.slice(2), root);
  const t0 = performance.now();
  const results = generateDemo({ scale: DEMO_SCALES[o.scale], seed: o.seed, outDir: o.out, truthDir: o.truth, only: o.only });
  for (const r of results) console.log(`demo: ${r.id} (${o.scale}, seed ${o.seed}): ${r.triangles} triangles, ${r.files} files in ${(r.ms / 1000).toFixed(1)} s`);
  console.log(`demo: done in ${((performance.now() - t0) / 1000).toFixed(1)} s -> ${o.out}`);
}
