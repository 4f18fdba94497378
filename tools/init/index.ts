// `fadeatlas init <model>`: turns a model as museums export it (GLB, glTF + files, OBJ + MTL + texture
// pages) into an object folder that validates: one base-colour atlas on TEXCOORD_0 (kept when the
// model already has one, baked otherwise), the model re-written as GLB, object.json with proposed regions.
import { mkdir, writeFile, readFile } from 'node:fs/promises';
import { dirname, join, relative, resolve } from 'node:path';
import { existsSync } from 'node:fs';
import { initCore, modelKindOf, InitError, DEFAULT_ATLAS_SIZE, type InitCoreOptions, type InitResult } from '../../src/init';
import { folderReader, modelIo } from './readModel';
import { decodeImage } from './decodeImage';
import { xatlasNode } from './xatlasNode';

export { InitError, DEFAULT_ATLAS_SIZE } from '../../src/init';

export interface InitOptions extends InitCoreOptions {
  out?: string;
}

export const INIT_USAGE = `  init <model.glb | model.gltf | model.obj>  make an object folder from a model: one base-colour atlas
                                           (kept or baked), the model as GLB, object.json with proposed regions
      --out DIR  --id ID  --title TEXT  --uv N|new  --variant NAME  --atlas-size PX  --fugitive c1,c2  --metres-per-unit M
                                           (--uv new: a fresh UV layout by xatlas, as when no set fits)`;

/** What init made (the core's result) and where the CLI wrote it. */
export interface InitReport extends Pick<InitResult, 'manifest' | 'atlas' | 'uvSet' | 'uvStats' | 'proposal' | 'coverage' | 'rgba' | 'warnings'> {
  folder: string;
  objectJson: string;
}

export function parseInitArgs(args: string[]): { model: string; options: InitOptions } {
  const options: InitOptions = { atlasSize: DEFAULT_ATLAS_SIZE, fugitive: [], gutterPx: 4, seed: 1 };
  let model: string | undefined;
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const value = (): string => {
      const v = args[++i];
      if (v === undefined) throw new InitError(`${a} needs a value`);
      return v;
    };
    const whole = (min: number, max: number): number => {
      const raw = value();
      const v = Number(raw);
      if (!Number.isInteger(v) || v < min || v > max) throw new InitError(`${a} needs a whole number ${min}..${max}, got ${raw}`);
      return v;
    };
    if (a === '--out') options.out = value();
    else if (a === '--id') options.id = value();
    else if (a === '--title') options.title = value();
    else if (a === '--uv') {
      if (args[i + 1] === 'new') {
        i++;
        options.unwrap = true;
      } else options.uv = whole(0, 7);
    }
    else if (a === '--variant') options.variant = value();
    else if (a === '--atlas-size') options.atlasSize = whole(16, 8192);
    else if (a === '--gutter') options.gutterPx = whole(0, 64);
    else if (a === '--fugitive') options.fugitive = value().split(',').map((s) => s.trim()).filter(Boolean);
    else if (a === '--metres-per-unit') {
      const raw = value();
      const v = Number(raw);
      if (!(v > 0) || !Number.isFinite(v)) throw new InitError(`--metres-per-unit needs a number > 0, got ${raw}`);
      options.metresPerUnit = v;
    } else if (a.startsWith('--')) throw new InitError(`unknown option ${a}`);
    else if (model) throw new InitError(`one model at a time (got ${model} and ${a})`);
    else model = a;
  }
  if (!model) throw new InitError('name a model file (.glb, .gltf or .obj)');
  return { model, options };
}

export async function runInit(modelPath: string, options: InitOptions, log: (line: string) => void = () => {}): Promise<InitReport> {
  if (!existsSync(modelPath)) throw new InitError(`${modelPath} does not exist`);
  modelKindOf(modelPath);
  const result = await initCore(
    { name: modelPath, bytes: new Uint8Array(await readFile(modelPath)), read: folderReader(dirname(modelPath)) },
    options,
    { io: await modelIo(), decodeImage, unwrap: xatlasNode },
    log,
  );
  const folder = resolve(options.out ?? join('public', 'datasets', result.id));
  await mkdir(folder, { recursive: true });
  for (const [name, bytes] of result.files) await writeFile(join(folder, name), bytes);
  const objectJson = join(folder, 'object.json');
  const { manifest, uvSet: set } = result;
  const fugitive = new Set(options.fugitive);
  const rel = relative(process.cwd(), folder) || '.';
  log(`wrote ${rel}/object.json, atlas.png, model.glb (UV set ${set} as TEXCOORD_0)`);
  log('check next:');
  log(`  - model.captureIlluminant: the capture light is unknown (read as D65); state it if the scan's light is known`);
  log(`  - model.metresPerUnit: ${manifest.model.metresPerUnit} (the model is ${result.sizeM.toPrecision(3)} m across, its bounding box's largest side)`);
  log(`  - regions: none is fugitive${fugitive.size ? ` except ${[...fugitive].join(', ')}` : ''}; tune them in the curator (?curator=1) or re-run with --fugitive c1,c2`);
  log(`  - then: npm run fadeatlas -- validate ${rel} && npm run bake -- ${rel}`);
  return { folder, objectJson, manifest, atlas: result.atlas, uvSet: set, uvStats: result.uvStats, proposal: result.proposal, coverage: result.coverage, rgba: result.rgba, warnings: result.warnings };
}

/** The CLI entry: returns the exit status. */
export async function initCommand(args: string[], log: (line: string) => void): Promise<number> {
  const { model, options } = parseInitArgs(args);
  await runInit(model, options, log);
  return 0;
}
