// The fadeatlas command line: `validate` an object folder, `bake` its derived assets (the
// segmentation atlas; abundance maps where the object has a hyperspectral detail) and report its
// spectral `timeline`. It runs the
// same pure modules as the browser, so a rule baked here equals what the curator saw on screen.
import { existsSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { basename, dirname, posix, relative, resolve, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  BudgetError, DEFAULT_BUDGET, FileHeaderError, checkImageFile, loadObject, formatProblems, checkBudget, resolveBudget,
  serializeObject, ManifestError, regionRulesOf, RegionRulesError, gpuCopyWarning, type ObjectManifest, type Problem, type ResourceBudget,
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
import { readAtlasRgba, AtlasReadError } from './atlasImage';
import { FolderAccessError, ObjectFolder } from './objectFolder';
import { initCommand, INIT_USAGE, InitError } from './init';
import { detailWarnings, modelWarnings } from './plausibility';
import { timelineReport, timelineReportLines, TimelineReportError } from './timelineReport';
import { decodeSegmentationPng } from '../src/segmentation';

export class CliError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CliError';
  }
}

const USAGE = `usage: fadeatlas <command> [options]

commands:
${INIT_USAGE}
  validate <object-folder | object.json>   check object.json and the files it names, list every problem
                                           and the plausibility warnings (--json: one JSON object on stdout)
  timeline <object-folder | object.json>   the spectral timeline the app builds: how the dyes are read
                                           (Kubelka-Munk or areas, and why), kinetics, today's dose, "made",
                                           the predicted change at 10/25/50/100 years with its band (--json)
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
  validate, timeline and bake take --budget <file.json>: limits over the defaults (README, "Hostile input")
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

export { readAtlasRgba } from './atlasImage';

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

export async function bake(objectJson: string, options: BakeOptions): Promise<{ warnings: Problem[] }> {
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
  // Plausibility (src/dataset/plausibility.ts): warnings, printed and returned; the bake goes on.
  const warnings: Problem[] = modelWarnings(mesh, manifest);
  let updated: ObjectManifest = { ...manifest, segmentation: { path: segPath, encoding: 'label-ids' } };
  if (options.unmix && manifest.hyperspectral?.length) {
    updated = await bakeUnmixing(folder, updated, progressPrinter('unmixing'), log, budget, {
      workers: options.workers || undefined,
      blockBytes: options.blockMb * 1024 * 1024,
    });
  }
  // After the unmixing: a scan over the budget is compared through the sample it wrote, never read whole.
  warnings.push(...(await detailWarnings(access, objectJson, updated, rgba, result.labels, budget, log)));
  if (options.ktx2) {
    log(`GPU copies (ASTC 4x4 + BC7 KTX2 from UASTC level ${options.ktx2Level}, with mipmaps):`);
    const gpu = await bakeGpuTextures(folder, updated, { rgba, width, height }, { level: options.ktx2Level, log });
    updated = gpu.manifest;
    for (const [field, q] of Object.entries(gpu.quality)) if (q.deltaE) warnings.push(...[gpuCopyWarning(field, q.deltaE)].filter((w) => w !== null));
  }
  for (const w of warnings) log(`warning: ${w.path}: ${w.message}`);
  await access.write(basename(objectJson), serializeObject(updated), 'object.json');
  log(`wrote ${segPath}${options.ktx2 ? ', the KTX2 copies' : ''} and updated object.json in ${((performance.now() - started) / 1000).toFixed(1)} s`);
  return { warnings };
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
async function checkFiles(access: ObjectFolder, manifest: ObjectManifest, budget: Readonly<ResourceBudget>): Promise<Awaited<ReturnType<typeof readModel>>> {
  const mesh = await readModel(access, manifest, budget);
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
  return mesh;
}

/** validate's plausibility warnings: the model's, and (once a segmentation is baked) each hyperspectral detail's colour. */
async function validateWarnings(access: ObjectFolder, file: string, manifest: ObjectManifest, mesh: Awaited<ReturnType<typeof readModel>>, budget: Readonly<ResourceBudget>): Promise<Problem[]> {
  const warnings = modelWarnings(mesh, manifest);
  if (manifest.hyperspectral?.length && manifest.segmentation) {
    const { rgba } = await readAtlasRgba(access, manifest, budget);
    const { labels } = decodeSegmentationPng(await access.read(manifest.segmentation.path, 'segmentation.path'));
    if (labels.length * 4 === rgba.length) warnings.push(...(await detailWarnings(access, file, manifest, rgba, labels, budget, log)));
  }
  return warnings;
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
  let json = false;
  try {
    switch (command) {
      case 'validate': {
        json = rest.includes('--json');
        const budget = await budgetOption(rest);
        const file = objectJsonPathOf(rest.filter((a, i) => a !== '--budget' && a !== '--json' && rest[i - 1] !== '--budget')[0]);
        const access = await openObjectFolder(file, budget);
        const { manifest, warnings } = await loadObject(access.fetcher(), file);
        // The files object.json names must be readable inside the folder and within the budget too.
        const mesh = await checkFiles(access, manifest, budget);
        warnings.push(...(await validateWarnings(access, file, manifest, mesh, budget)));
        for (const w of warnings) log(`warning: ${w.path}: ${w.message}`);
        log(`${manifest.id}: object.json is valid`);
        if (json) process.stdout.write(JSON.stringify({ id: manifest.id, valid: true, problems: [], warnings }) + '\n');
        return 0;
      }
      case 'timeline': {
        json = rest.includes('--json');
        const budget = await budgetOption(rest);
        const file = objectJsonPathOf(rest.filter((a, i) => a !== '--budget' && a !== '--json' && rest[i - 1] !== '--budget')[0]);
        const report = await timelineReport(file, await openObjectFolder(file, budget), budget);
        for (const line of timelineReportLines(report)) log(line);
        if (json) process.stdout.write(JSON.stringify(report) + '\n');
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
    if (json) {
      const problems: Problem[] = e instanceof ManifestError ? e.problems : [{ path: '', message: (e as Error)?.message ?? String(e) }];
      process.stdout.write(JSON.stringify({ valid: false, problems, warnings: [] }) + '\n');
    }
    if (e instanceof ManifestError) log(`error: object.json has problems:\n${formatProblems(e.problems)}`);
    else if (e instanceof CliError || e instanceof FolderAccessError || e instanceof InitError || e instanceof AtlasReadError || e instanceof TimelineReportError) log(`error: ${e.message}`);
    else if (e instanceof BudgetError || e instanceof FileHeaderError) log(`error: refused: ${e.message}`);
    else log(`error: ${(e as Error)?.message ?? e}`);
    return 1;
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.exitCode = await main(process.argv.slice(2));
}
