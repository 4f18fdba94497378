// CLI of the rich demo world (tools/demo/richWorld.ts): tsx tools/demo/generateRich.ts [--out DIR]
// [--pixel-mm MM]. Writes <out>/<id>-rich/ for the kimono and the dress: the spectral part of the
// object (spectra CSVs, the ENVI detail, spectral.json) with truth.json and the per-pixel truth
// next to it (default out: generated/rich, never served). Not run by `npm run demo`.
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildRichObject, dressRichSpec, kimonoRichSpec, RICH_PIXEL_MM, RichWorld, writeRichObject } from './richWorld';

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const root = fileURLToPath(new URL('../../', import.meta.url));
  let out = resolve(root, 'generated/rich');
  let pixelMm = RICH_PIXEL_MM;
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    if (argv[i] === '--out' && argv[i + 1]) out = resolve(argv[i + 1]);
    else if (argv[i] === '--pixel-mm' && Number(argv[i + 1]) > 0) pixelMm = Number(argv[i + 1]);
    else throw new Error(`generateRich: bad argument '${argv[i]}'; usage: --out DIR --pixel-mm MM`);
  }
  for (const spec of [kimonoRichSpec(), dressRichSpec()]) {
    const t0 = performance.now();
    const obj = buildRichObject(new RichWorld(spec), pixelMm);
    const files = writeRichObject(obj, resolve(out, obj.manifest.id));
    console.log(`rich: ${obj.manifest.id}: ${obj.detail.cube.width} x ${obj.detail.cube.height} px, ${files.length} files in ${((performance.now() - t0) / 1000).toFixed(1)} s -> ${resolve(out, obj.manifest.id)}`);
  }
}
