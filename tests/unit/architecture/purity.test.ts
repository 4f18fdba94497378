// The pure modules (colour, spectral, segmentation, dataset) must run unchanged in Node, a Worker and
// the CLI: no three.js, no DOM, no Vite-only imports, and only the internal imports DESIGN.md allows.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { execFileSync } from 'node:child_process';

const root = resolve(import.meta.dirname, '../../..');
const src = join(root, 'src');

const PURE = ['colour', 'spectral', 'segmentation', 'dataset'] as const;
type Pure = (typeof PURE)[number];
const ALLOWED: Record<Pure, Pure[]> = {
  colour: [],
  spectral: ['colour'],
  segmentation: ['colour'],
  dataset: ['colour', 'spectral', 'segmentation'],
};
const BARE_ALLOWED = new Set(['ml-matrix', 'geotiff', 'fast-png']);
const DOM_GLOBALS = /\b(window|document|navigator|localStorage|HTMLElement|HTMLCanvasElement|requestAnimationFrame)\b\s*[.(]/;

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? walk(p) : /\.(ts|mts|js|mjs|cjs)$/.test(f) ? [p] : [];
  });
}

function stripComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
}

/** Every problem with one source file of pure module `mod`, as readable strings. */
export function purityProblems(mod: Pure, file: string, code: string): string[] {
  const problems: string[] = [];
  const body = stripComments(code);
  const specifiers = [...body.matchAll(/(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|import\s*\(\s*['"]([^'"]+)['"]\s*\)|import\s+['"]([^'"]+)['"]/g)].map(
    (m) => m[1] ?? m[2] ?? m[3],
  );
  for (const spec of specifiers) {
    if (/\?(raw|url|worker|inline|sharedworker)\b/.test(spec)) problems.push(`${file}: Vite-only import "${spec}"`);
    if (spec === 'three' || spec.startsWith('three/')) problems.push(`${file}: imports three.js ("${spec}")`);
    if (spec === 'lil-gui') problems.push(`${file}: imports lil-gui`);
    if (spec.startsWith('.')) {
      const target = relative(src, resolve(dirname(file), spec)).split(/[\\/]/)[0];
      if (target !== mod && !(ALLOWED[mod] as string[]).includes(target)) {
        problems.push(`${file}: imports src/${target} ("${spec}"), which ${mod}/ may not use`);
      }
    } else if (!spec.startsWith('node:') && !BARE_ALLOWED.has(spec) && !spec.startsWith('three')) {
      problems.push(`${file}: imports package "${spec}", not on the pure modules' list`);
    } else if (spec.startsWith('node:')) {
      problems.push(`${file}: imports Node built-in "${spec}" (pure modules also run in the browser)`);
    }
  }
  const dom = DOM_GLOBALS.exec(body);
  if (dom) problems.push(`${file}: uses the DOM global "${dom[1]}"`);
  return problems;
}

describe('pure modules', () => {
  it('the checker itself flags three.js, DOM, Vite-only and forbidden internal imports', () => {
    const f = join(src, 'colour/x.ts');
    expect(purityProblems('colour', f, "import { Vector3 } from 'three';")).toHaveLength(1);
    expect(purityProblems('colour', f, "import shader from '../../shaders/a.glsl?raw';")).not.toHaveLength(0);
    expect(purityProblems('colour', f, 'const w = window.innerWidth;')).toHaveLength(1);
    expect(purityProblems('colour', f, "import { unmix } from '../spectral';")).toHaveLength(1);
    expect(purityProblems('spectral', join(src, 'spectral/y.ts'), "import { xyzToLab } from '../colour';")).toEqual([]);
    expect(purityProblems('colour', f, '// window.foo() in a comment is fine')).toEqual([]);
  });

  for (const mod of PURE) {
    it(`src/${mod} imports neither three.js, the DOM nor Vite-only modules`, () => {
      const files = walk(join(src, mod));
      expect(files.length, `src/${mod} has no source files`).toBeGreaterThan(0);
      const problems = files.flatMap((f) => purityProblems(mod, relative(root, f), readFileSync(f, 'utf8')));
      expect(problems).toEqual([]);
    });
  }

  it('src/init (init\'s core, run by the CLI and a Worker) imports no Node built-in, no sharp, no three.js and no DOM', () => {
    const files = walk(join(src, 'init'));
    expect(files.length).toBeGreaterThan(5);
    const allowed = new Set(['fast-png', '@gltf-transform/core', '@gltf-transform/extensions', '@gltf-transform/functions']);
    const problems = files.flatMap((f) => {
      const body = stripComments(readFileSync(f, 'utf8'));
      const specs = [...body.matchAll(/(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|import\s*\(\s*['"]([^'"]+)['"]\s*\)/g)].map((m) => m[1] ?? m[2]);
      const out: string[] = [];
      for (const spec of specs) {
        if (spec.startsWith('.')) {
          const target = relative(src, resolve(dirname(f), spec)).split(/[\\/]/)[0];
          if (target !== 'init' && !(PURE as readonly string[]).includes(target)) out.push(`${relative(root, f)}: imports src/${target}`);
        } else if (!allowed.has(spec)) out.push(`${relative(root, f)}: imports "${spec}"`);
      }
      // (`document` is a glTF-Transform Document here, so only the browser globals that cannot be one)
      const dom = /\b(window|navigator|localStorage|HTMLElement|HTMLCanvasElement|requestAnimationFrame|process)\b\s*[.(]/.exec(body);
      if (dom) out.push(`${relative(root, f)}: uses the global "${dom[1]}"`);
      return out;
    });
    expect(problems).toEqual([]);
  });

  it('every pure index loads under plain Node (tsx), with no DOM', () => {
    const script = PURE.map((m) => `await import(${JSON.stringify(join(src, m, 'index.ts'))});`).join('\n') + "\nconsole.log('loaded');";
    const out = execFileSync(process.execPath, ['--import', 'tsx', '--input-type=module', '-e', script], {
      cwd: root,
      encoding: 'utf8',
      timeout: 60_000,
    });
    expect(out.trim()).toBe('loaded');
  });
});
