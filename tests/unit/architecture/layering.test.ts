// The import table of ../shared/docs/DESIGN.md, for the whole of src/: which module folder may
// import which (render imports neither app nor ui; ui does not import app; workers import only pure
// modules), and no import cycle anywhere in src/.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { cycles, importEdges, moduleOf, sourceFiles, type ImportEdge } from '../../support/importGraph';

const root = resolve(import.meta.dirname, '../../..');
const src = join(root, 'src');

const PURE = ['colour', 'spectral', 'segmentation', 'dataset'];
/**
 * What each folder of src/ may import besides itself. workers/ holds the thin worker entry points
 * and the page-side job client (DESIGN.md: "the worker client in workers/"); render, ui and app
 * start jobs through it, and it imports only pure modules.
 */
export const LAYERS: Record<string, string[]> = {
  colour: [],
  spectral: ['colour'],
  segmentation: ['colour'],
  dataset: ['colour', 'spectral', 'segmentation'],
  // `fadeatlas init`'s browser-safe core (glTF-Transform, no node:, no DOM): the CLI and the init worker run it.
  init: PURE,
  workers: [...PURE, 'init'],
  render: [...PURE, 'workers'],
  ui: [...PURE, 'workers', 'render'],
  // app imports only init/constants.ts (the page keeps glTF-Transform out of its bundle).
  app: [...PURE, 'init', 'workers', 'render', 'ui', 'sw'],
  // The kiosk's service worker runs alone in its own global: nothing of ours.
  sw: [],
  // Fitted data tables for the demo generator.
  'demo-data': [],
  // The page's entry point (index.html loads it): it starts app/boot.
  'main.ts': ['app'],
};

export function layeringProblems(edges: ImportEdge[], base: string): string[] {
  const problems: string[] = [];
  for (const e of edges) {
    const from = moduleOf(base, e.from);
    const to = moduleOf(base, e.to);
    if (from === to) continue;
    const allowed = LAYERS[from];
    if (!allowed) problems.push(`${relative(root, e.from)}: src/${from} is not in the layer table`);
    else if (!allowed.includes(to)) problems.push(`${relative(root, e.from)} imports src/${to} ("${e.specifier}"), which src/${from} may not use`);
  }
  return problems;
}

describe('layering (DESIGN.md import table)', () => {
  it('the checker flags an upward import and a cycle', () => {
    const f = (p: string) => join(src, p);
    expect(layeringProblems([{ from: f('render/a.ts'), to: f('app/b.ts'), specifier: '../app/b' }], src)).toHaveLength(1);
    expect(layeringProblems([{ from: f('ui/a.ts'), to: f('app/b.ts'), specifier: '../app/b' }], src)).toHaveLength(1);
    expect(layeringProblems([{ from: f('workers/a.ts'), to: f('render/b.ts'), specifier: '../render/b' }], src)).toHaveLength(1);
    expect(layeringProblems([{ from: f('app/a.ts'), to: f('render/b.ts'), specifier: '../render/b' }], src)).toEqual([]);
    const cyc = cycles([
      { from: 'a', to: 'b', specifier: '' },
      { from: 'b', to: 'c', specifier: '' },
      { from: 'c', to: 'a', specifier: '' },
      { from: 'c', to: 'd', specifier: '' },
    ]);
    expect(cyc).toEqual([['a', 'b', 'c']]);
  });

  it('every folder of src/ is in the table', () => {
    const folders = new Set(sourceFiles(src).map((f) => moduleOf(src, f)));
    expect([...folders].filter((m) => !(m in LAYERS))).toEqual([]);
  });

  it('every import in src/ follows the table', () => {
    const edges = importEdges(src);
    expect(edges.length).toBeGreaterThan(200);
    expect(layeringProblems(edges, src)).toEqual([]);
  });

  it('no source file is over 500 lines, except data tables', () => {
    const tables = /^(colour\/data|demo-data)\//;
    const long = sourceFiles(src)
      .filter((f) => !tables.test(relative(src, f).replace(/\\/g, '/')))
      .map((f) => ({ f: relative(root, f), lines: readFileSync(f, 'utf8').split('\n').length }))
      .filter((x) => x.lines > 500);
    expect(long).toEqual([]);
  });

  it('src/ has no import cycle', () => {
    const found = cycles(importEdges(src)).map((c) => c.map((f) => relative(src, f)).join(' -> '));
    expect(found).toEqual([]);
  });
});
