// Generates the demo objects into a datasets folder and refreshes its index.json, which lists every
// folder holding an object.json (so a museum's own objects dropped beside the demos are listed too).
import { existsSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { join } from 'node:path';
import type { DemoScale } from './demoScale';
import { dressGarment } from './dressGarment';
import { generateObject } from './generateObject';
import { kimonoGarment } from './kimonoGarment';
import { writeFileMkdir } from './pngFile';

export const DEFAULT_SEED = 1887;

export interface GenerateDemoOptions {
  scale: DemoScale;
  seed: number;
  outDir: string;
  truthDir: string;
  only?: 'kimono' | 'dress';
}

export function generateDemo(o: GenerateDemoOptions): Array<{ id: string; triangles: number; files: number; ms: number }> {
  const garments = [kimonoGarment(o.seed), dressGarment(o.seed + 1)].filter((g) => !o.only || g.id === o.only);
  const results = garments.map((g) => {
    // A demo's folder is wholly generated (and baked): start it empty, so no file of an older
    // generator or bake lingers (and gets served).
    rmSync(join(o.outDir, g.id), { recursive: true, force: true });
    const r = generateObject(g, o.scale, o.seed, o.outDir, o.truthDir);
    return { id: g.id, triangles: r.triangles, files: r.files.length, ms: r.ms };
  });
  writeDatasetIndex(o.outDir);
  return results;
}

/** public/datasets/index.json: every sub-folder with an object.json, sorted by folder name. */
export function writeDatasetIndex(datasetsDir: string): void {
  const objects: Array<{ id: string; path: string; title: string }> = [];
  const names = existsSync(datasetsDir) ? readdirSync(datasetsDir).sort() : [];
  for (const name of names) {
    const file = join(datasetsDir, name, 'object.json');
    if (!statSync(join(datasetsDir, name)).isDirectory() || !existsSync(file)) continue;
    let title = name;
    let id = name;
    try {
      const json = JSON.parse(readFileSync(file, 'utf8')) as { id?: unknown; title?: unknown };
      if (typeof json.title === 'string') title = json.title;
      if (typeof json.id === 'string') id = json.id;
    } catch {
      // A broken object.json is still listed: the app's validator reports what is wrong with it.
    }
    objects.push({ id, path: `${name}/object.json`, title });
  }
  writeFileMkdir(join(datasetsDir, 'index.json'), JSON.stringify({ format: 'fadeatlas-index/1', objects }, null, 2) + '\n');
}
