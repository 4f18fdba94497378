// The fadeatlas command line: `validate` an object folder and `bake` its derived assets (the
// segmentation atlas now; abundance maps where the object has a hyperspectral detail). It runs the
// same pure modules as the browser, so a rule baked here equals what the curator saw on screen.
import { existsSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { basename, dirname, posix, relative, resolve, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import {
  BudgetError, DEFAULT_BUDGET, FileHeaderError, checkImageFile, loadObject, formatProblems, pngDecodedBytes, checkBudget, resolveBudget,
  serializeObject, ManifestError, regionRulesOf, RegionRulesError, type ObjectManifest, type ResourceBudget,
} from '../src/dataset';
import {
  encodeSegmentationPng,
  regionAreaStats,
  segmentAtlas,
  SEGMENTATION_DEFAULTS,
  type RegionRule,
} from '../src/segmentation';
import { readMeshData } from './glbMesh';
import { bakeUnmixing } from './bakeUnmixing';
import { bakeGpuTextures } from './bakeGpuTextures';
import { rgba8OfPng } from './pngRgba';
import { FolderAccessError, ObjectFolder } from './objectFolder';
import { initCommand, INIT_USAGE, InitError } from './init';

export class CliError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CliError';
  }
}

const USAGE = `usage: fadeatlas <command> [options]

commands:
${INIT_USAGE}
  validate <object-folder | object.json>   check object.json and list every problem
  bake <object-folder | object.json>       write the segmentation atlas (and, with a hyperspectral
                                           detail, the abundance maps), then update object.json
      --open R         opening radius in texels (default ${SEGMENTATION_DEFAULTS.openRadius})
      --close R        closing radius in texels (default ${SEGMENTATION_DEFAULTS.closeRadius})
      --min-component N   drop region components smaller than N texels (default ${SEGMENTATION_DEFAULTS.minComponentTexels})
      --max-hole N     fill holes up to N texels (default ${SEGMENTATION_DEFAULTS.maxHoleTexels})
      --gutter PX      dilate each chart's labels PX texels into the gutter (default ${SEGMENTATION_DEFAULTS.gutterPx})
      --no-unmix       skip the hyperspectral unmixing
      --no-ktx2        write no GPU copies (ASTC + BC7 KTX2s) of the atlas and mockup maps
      --ktx2-level N   UASTC quality level 0 (fastest) .. 4 (default 1)
      --workers N      unmixing worker threads (default: one per core; 0 = the default)
      --block-mb N     MiB of Float32 per streamed block of cube lines (default 8)
  validate and bake take --budget <file.json>: limits over the defaults (README, "Hostile input")
  help                                     this text`;

export interface BakeOptions {
  open: number;
  close: number;
  minComponent: number;
  maxHole: number;
  gutter: number;
  unmix: boolean;
  /** Write KTX2 (UASTC) GPU copies of the atlas and the 8-bit mockup maps. */
  ktx2: boolean;
  ktx2Level: number;
  /** Unmixing worker threads; 0 = one per core. */
  workers: number;
  /** MiB of Float32 per streamed block of cube lines. */
  blockMb: number;
  /** The resource budget every file is checked against (DEFAULT_BUDGET unless --budget). */
  budget?: Readonly<ResourceBudget>;
}

function objectJsonPathOf(arg: string | undefined): string {
  if (!arg) throw new CliError('name an object folder (or its object.json)');
  const p = resolve(arg);
  if (!existsSync(p)) throw new CliError(`${arg} does not exist`);
  const file = statSync(p).isDirectory() ? join(p, 'object.json') : p;
  if (!existsSync(file)) throw new CliError(`${arg} has no object.json`);
  return file;
}

/** The largest single file the CLI reads: a cube's data file or any decoded file, whichever is larger. */
const maxReadBytes = (budget: Readonly<ResourceBudget>): number => Math.max(budget.maxCubeBytes, budget.maxDecompressedBytes);

/** The object's folder, confined: every read and write of the CLI goes through it. */
export async function openObjectFolder(objectJson: string, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET): Promise<ObjectFolder> {
  return ObjectFolder.open(dirname(objectJson), maxReadBytes(budget));
}

function log(message: string): void {
  process.stderr.write(message + '\n');
}

function progressPrinter(label: string): (fraction: number, stage?: string) => void {
  let last = -1;
  const tty = process.stderr.isTTY;
  return (fraction, stage) => {
    const pct = Math.round(fraction * 100);
    if (pct === last) return;
    if (!tty && pct % 10 !== 0 && pct !== 100) return;
    last = pct;
    const line = `${label}: ${String(pct).padStart(3)} %${stage ? ` (${stage})` : ''}`;
    if (tty) process.stderr.write(`\r${line.padEnd(60)}${pct === 100 ? '\n' : ''}`);
    else log(line);
  };
}

/** RGBA bytes of a decoded 8-bit PNG atlas, whatever its channel count (the atlas may be RGB). */
export function toRgba8(png: ReturnType<typeof decode>): Uint8Array {
  const rgba = rgba8OfPng(png);
  if (!rgba) throw new CliError(`the atlas is a ${png.depth}-bit PNG; an 8-bit sRGB atlas is needed`);
  return rgba;
}

export async function readAtlasRgba(
  folder: ObjectFolder, manifest: ObjectManifest, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
): Promise<{ rgba: Uint8Array; width: number; height: number }> {
  const bytes = await folder.read(manifest.model.atlas.path, 'model.atlas.path');
  const { widthPx: declaredWidth, heightPx: declaredHeight } = manifest.model.atlas;
  // The header first, as the app does: size against the budget and object.json before decoding.
  try {
    const header = checkImageFile(bytes, budget, `the atlas ${manifest.model.atlas.path}`);
    if (header.format !== 'png') throw new CliError(`model.atlas.path: ${manifest.model.atlas.path} is a ${header.format} image; bake reads PNG atlases`);
    if (header.width !== declaredWidth || header.height !== declaredHeight) {
      throw new CliError(`model.atlas: ${manifest.model.atlas.path} is ${header.width} x ${header.height} px but object.json says ${declaredWidth} x ${declaredHeight}`);
    }
    checkBudget(budget, 'maxDecompressedBytes', pngDecodedBytes(bytes), `the atlas ${manifest.model.atlas.path} decoded`);
  } catch (e) {
    if (e instanceof CliError) throw e;
    throw new CliError(`model.atlas.path: ${manifest.model.atlas.path} ${e instanceof BudgetError ? `refused: ${e.message}` : (e as Error).message}`);
  }
  let png;
  try {
    png = decode(bytes);
  } catch (e) {
    throw new CliError(`model.atlas.path: ${manifest.model.atlas.path} is not a readable PNG (${(e as Error).message})`);
  }
  const { widthPx, heightPx } = manifest.model.atlas;
  if ((widthPx && png.width !== widthPx) || (heightPx && png.height !== heightPx)) {
    throw new CliError(`model.atlas: ${manifest.model.atlas.path} is ${png.width} x ${png.height} px but object.json says ${widthPx} x ${heightPx}`);
  }
  return { rgba: toRgba8(png), width: png.width, height: png.height };
}

/** The regions' rules (the app's and the curator's: src/dataset/regionRules.ts), refusals as CLI errors. */
export function rulesOf(manifest: ObjectManifest): RegionRule[] {
  try {
    return regionRulesOf(manifest);
  } catch (e) {
    if (e instanceof RegionRulesError) throw new CliError(e.message);
    throw e;
  }
}

/** Reads the model through the confined folder: its bytes, and the buffers it names beside it. */
async function readModel(access: ObjectFolder, manifest: ObjectManifest, budget: Readonly<ResourceBudget>) {
  const modelPath = manifest.model.gltf;
  const modelDir = posix.dirname(modelPath);
  const bytes = await access.read(modelPath, 'model.gltf');
  return readMeshData(bytes, modelPath, {
    budget,
    readResource: (path) => access.read(modelDir === '.' ? path : `${modelDir}/${path}`, `model.gltf (${modelPath}) buffer ${path}`),
  });
}

export async function bake(objectJson: string, options: BakeOptions): Promise<void> {
  const started = performance.now();
  const folder = dirname(objectJson);
  const budget = options.budget ?? DEFAULT_BUDGET;
  const access = await openObjectFolder(objectJson, budget);
  const { manifest } = await loadObject(access.fetcher(), objectJson);
  log(`baking ${manifest.id} (${relative(process.cwd(), folder) || '.'})`);
  const rules = rulesOf(manifest);
  const [{ rgba, width, height }, mesh] = await Promise.all([
    readAtlasRgba(access, manifest, budget),
    readModel(access, manifest, budget),
  ]);
  log(`atlas ${width} x ${height}, ${mesh.triangles} triangles, ${rules.length} regions`);
  const result = await segmentAtlas(rgba, width, height, {
    rules,
    openRadius: options.open,
    closeRadius: options.close,
    minComponentTexels: options.minComponent,
    maxHoleTexels: options.maxHole,
    uv: { uvs: mesh.uvs, indices: mesh.indices },
    gutterPx: options.gutter,
    onProgress: progressPrinter('segmentation'),
  });
  const segPath = manifest.segmentation?.path ?? 'segmentation.png';
  await access.write(segPath, encodeSegmentationPng(result.labels, width, height), 'segmentation.path');
  const areas = regionAreaStats(result.labels, width, height, rules.length, { positions: mesh.positions, uvs: mesh.uvs, indices: mesh.indices });
  for (const [i, r] of rules.entries()) {
    const a = areas[i];
    log(`  ${r.id.padEnd(16)} ${String(a.texels).padStart(9)} texels  ${(100 * a.surfaceFraction).toFixed(1).padStart(5)} % of the surface`);
  }
  let updated: ObjectManifest = { ...manifest, segmentation: { path: segPath, encoding: 'label-ids' } };
  if (options.unmix && manifest.hyperspectral?.length) {
    updated = await bakeUnmixing(folder, updated, progressPrinter('unmixing'), log, budget, {
      workers: options.workers || undefined,
      blockBytes: options.blockMb * 1024 * 1024,
    });
  }
  if (options.ktx2) {
    log(`GPU copies (ASTC 4x4 + BC7 KTX2 from UASTC level ${options.ktx2Level}, with mipmaps):`);
    updated = (await bakeGpuTextures(folder, updated, { rgba, width, height }, { level: options.ktx2Level, log })).manifest;
  }
  await access.write(basename(objectJson), serializeObject(updated), 'object.json');
  log(`wrote ${segPath}${options.ktx2 ? ', the KTX2 copies' : ''} and updated object.json in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}

/** `--budget <file.json>`: a JSON object of budget limits over the defaults, checked by name. */
async function budgetOption(args: string[]): Promise<Readonly<ResourceBudget>> {
  const at = args.indexOf('--budget');
  if (at < 0) return DEFAULT_BUDGET;
  const file = args[at + 1];
  if (!file) throw new CliError('--budget needs a JSON file of limits');
  let json: unknown;
  try {
    json = JSON.parse(await readFile(file, 'utf8'));
  } catch (e) {
    throw new CliError(`--budget ${file}: not readable JSON (${(e as Error).message})`);
  }
  const { budget, problems } = resolveBudget(json, 'budget');
  if (problems.length) throw new CliError(`--budget ${file}:\n${formatProblems(problems)}`);
  return budget;
}

/** Reads the model and every image object.json names, by the same header checks as the app. */
async function checkFiles(access: ObjectFolder, manifest: ObjectManifest, budget: Readonly<ResourceBudget>): Promise<void> {
  await readModel(access, manifest, budget);
  const images: [string, string][] = [['model.atlas.path', manifest.model.atlas.path]];
  if (manifest.segmentation) images.push(['segmentation.path', manifest.segmentation.path]);
  manifest.mockups?.forEach((m, i) => {
    for (const role of ['diffuse', 'normal', 'specular', 'roughness'] as const) images.push([`mockups[${i}].maps.${role}.path`, m.maps[role].path]);
  });
  manifest.photos?.forEach((p, i) => images.push([`photos[${i}].path`, p.path]));
  let texels = 0;
  for (const [field, path] of images) {
    const bytes = await access.read(path, field);
    try {
      const header = checkImageFile(bytes, budget, path);
      if (!field.startsWith('photos')) texels += header.width * header.height;
    } catch (e) {
      throw new CliError(`${field}: ${path} ${e instanceof BudgetError ? `refused: ${e.message}` : (e as Error).message}`);
    }
  }
  checkBudget(budget, 'maxTotalTexels', texels, "the object's textures");
}

const S = SEGMENTATION_DEFAULTS;
export const DEFAULT_BAKE_OPTIONS: Readonly<BakeOptions> = Object.freeze({
  open: S.openRadius,
  close: S.closeRadius,
  minComponent: S.minComponentTexels,
  maxHole: S.maxHoleTexels,
  gutter: S.gutterPx,
  unmix: true,
  ktx2: true,
  ktx2Level: 1,
  workers: 0,
  blockMb: 8,
});

function parseBakeOptions(args: string[]): { target?: string; options: BakeOptions } {
  const options: BakeOptions = { ...DEFAULT_BAKE_OPTIONS };
  let target: string | undefined;
  const numeric: Record<string, keyof BakeOptions> = {
    '--open': 'open',
    '--close': 'close',
    '--min-component': 'minComponent',
    '--max-hole': 'maxHole',
    '--gutter': 'gutter',
    '--ktx2-level': 'ktx2Level',
    '--workers': 'workers',
    '--block-mb': 'blockMb',
  };
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    if (a === '--no-unmix') options.unmix = false;
    else if (a === '--budget') i++; // read by budgetOption
    else if (a === '--no-ktx2') options.ktx2 = false;
    else if (a in numeric) {
      const v = Number(args[++i]);
      if (!Number.isInteger(v) || v < 0) throw new CliError(`${a} needs a whole number >= 0, got ${args[i] ?? 'nothing'}`);
      if (a === '--ktx2-level' && v > 4) throw new CliError(`--ktx2-level is 0 .. 4, got ${v}`);
      if (a === '--block-mb' && v < 1) throw new CliError(`--block-mb needs a whole number >= 1, got ${v}`);
      (options[numeric[a]] as number) = v;
    } else if (a.startsWith('--')) throw new CliError(`unknown option ${a}`);
    else if (target) throw new CliError(`one object at a time (got ${target} and ${a})`);
    else target = a;
  }
  return { target, options };
}

export async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  try {
    switch (command) {
      case 'validate': {
        const budget = await budgetOption(rest);
        const file = objectJsonPathOf(rest.filter((a, i) => a !== '--budget' && rest[i - 1] !== '--budget')[0]);
        const access = await openObjectFolder(file, budget);
        const { manifest, warnings } = await loadObject(access.fetcher(), file);
        // The files object.json names must be readable inside the folder and within the budget too.
        await checkFiles(access, manifest, budget);
        for (const w of warnings) log(`warning: ${w.path}: ${w.message}`);
        log(`${manifest.id}: object.json is valid`);
        return 0;
      }
      case 'init':
        return await initCommand(rest, log);
      case 'bake': {
        const { target, options } = parseBakeOptions(rest);
        await bake(objectJsonPathOf(target), { ...options, budget: await budgetOption(rest) });
        return 0;
      }
      case undefined:
      case 'help':
      case '--help':
      case '-h':
        log(USAGE);
        return command ? 0 : 2;
      default:
        log(`unknown command "${command}"\n\n${USAGE}`);
        return 2;
    }
  } catch (e) {
    if (e instanceof ManifestError) log(`error: object.json has problems:\n${formatProblems(e.problems)}`);
    else if (e instanceof CliError || e instanceof FolderAccessError || e instanceof InitError) log(`error: ${e.message}`);
    else if (e instanceof BudgetError || e instanceof FileHeaderError) log(`error: refused: ${e.message}`);
    else log(`error: ${(e as Error)?.message ?? e}`);
    return 1;
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.exitCode = await main(process.argv.slice(2));
}
