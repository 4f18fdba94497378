// Worker entry point: `fadeatlas init` on dropped model files (src/init, the core the CLI runs),
// with the browser's image decoder and WebIO. Files come in and go out as bytes by path.
import { initCore, InitError, type InitCoreOptions } from '../init';
import type { ObjectManifest } from '../dataset';
import { decodeImageInBrowser } from './initImages';
import { initIo } from './initIo';
import { xatlasWeb } from './xatlasWeb';
import { serveJobs, USER_ERROR_PREFIX } from './protocol';

export interface InitJob {
  /** The model's path within the drop ("SheenChair/SheenChair.gltf"). */
  model: string;
  /** Every dropped file, by path within the drop. */
  files: { path: string; bytes: Uint8Array }[];
  options: InitCoreOptions;
  /** The app's decoders/ folder (absolute URL). */
  decoderBase: string;
}

export interface InitJobResult {
  manifest: ObjectManifest;
  files: { path: string; bytes: Uint8Array }[];
  log: string[];
  warnings: string[];
  ms: number;
  /** The model's variants and UV sets, and the options init ran with (the curator's re-run offers them). */
  variants: string[];
  uvSets: number[];
  options: InitCoreOptions;
}

serveJobs<InitJob, InitJobResult>(self as unknown as Parameters<typeof serveJobs>[0], async (job, progress) => {
  const t0 = performance.now();
  const byPath = new Map(job.files.map((f) => [f.path, f.bytes]));
  const slash = job.model.lastIndexOf('/');
  const folder = slash >= 0 ? job.model.slice(0, slash + 1) : '';
  const bytes = byPath.get(job.model);
  if (!bytes) throw new Error(`${job.model} is not among the dropped files`);
  const log: string[] = [];
  try {
    const result = await initCore(
      { name: job.model.slice(slash + 1), bytes, read: async (p) => byPath.get(folder + p) ?? null },
      job.options,
      { io: await initIo(bytes, job.decoderBase), decodeImage: decodeImageInBrowser, unwrap: xatlasWeb(job.decoderBase) },
      (line) => log.push(line),
      (f, stage) => progress(f, stage),
    );
    const files = [...result.files].map(([path, b]) => ({ path, bytes: b }));
    return { result: { manifest: result.manifest, files, log, warnings: result.warnings, ms: performance.now() - t0, variants: result.variants, uvSets: result.modelUvSets, options: job.options }, transfer: files.map((f) => f.bytes.buffer as ArrayBuffer) };
  } catch (e) {
    throw e instanceof InitError ? new Error(USER_ERROR_PREFIX + e.message) : e;
  }
});
