// The CLI's OpenEXR / Radiance HDR decode with a time limit, as the page has one (its worker is
// terminated after FLOAT_DECODE_TIMEOUT_MS): three.js's float parsers run in a child process
// (tools/floatDecodeChild.ts, through tsx as the CLI itself runs), killed when it takes too long, so
// a file that makes a parser spin cannot hang `bake`. The header was checked before (size, budget).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { FloatImageResult } from '../src/render/floatImage';

/** The CLI's limit: the page's 10 s plus the child's start (Node and tsx, about a second). */
export const CLI_FLOAT_DECODE_TIMEOUT_MS = 30_000;

const tsxLoader = pathToFileURL(createRequire(import.meta.url).resolve('tsx')).href;
const child = fileURLToPath(new URL('./floatDecodeChild.ts', import.meta.url));

/** Decodes in a child process; rejects with the parser's reason, or after timeoutMs with "took over ...; refused". */
export function decodeFloatImageLimited(kind: 'exr' | 'hdr', bytes: Uint8Array, timeoutMs = CLI_FLOAT_DECODE_TIMEOUT_MS): Promise<FloatImageResult> {
  const name = kind === 'exr' ? 'OpenEXR' : 'Radiance HDR';
  return new Promise((resolve, reject) => {
    const proc = spawn(process.execPath, ['--import', tsxLoader, child, kind], { stdio: ['pipe', 'pipe', 'pipe'] });
    const out: Buffer[] = [];
    const err: Buffer[] = [];
    let timedOut = false;
    const timer = setTimeout(() => {
      timedOut = true;
      proc.kill('SIGKILL');
    }, timeoutMs);
    proc.stdout.on('data', (c: Buffer) => out.push(c));
    proc.stderr.on('data', (c: Buffer) => err.push(c));
    proc.on('error', (e) => {
      clearTimeout(timer);
      reject(new Error(`could not start the ${name} decoder (${e.message})`));
    });
    proc.on('close', (code) => {
      clearTimeout(timer);
      if (timedOut) return reject(new Error(`took over ${timeoutMs / 1000} s to decode as ${name}; refused`));
      if (code !== 0) return reject(new Error(Buffer.concat(err).toString('utf8') || `the ${name} decoder stopped (exit ${code})`));
      const all = Buffer.concat(out);
      const width = all.readUInt32LE(0), height = all.readUInt32LE(4);
      const data = new Uint8Array(all.buffer, all.byteOffset + 8, all.byteLength - 8);
      if (data.length !== width * height * 4) return reject(new Error(`the ${name} decoder returned ${data.length} bytes for ${width} x ${height} px`));
      resolve({ width, height, data });
    });
    proc.stdin.on('error', () => {}); // a child killed early closes its stdin; the close handler reports
    proc.stdin.end(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  });
}
