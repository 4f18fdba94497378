// `fadeatlas timeline`: the spectral timeline the app builds, on the command line. The demo objects
// read by areas (their generator mixes fibre states by area); the demo kimono carrying the rich
// world's spectra and detail (tools/demo/richWorld.ts) reads by Kubelka-Munk with a change product;
// an object without spectral evidence is refused by name. One run spawns the CLI as a user would.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFile } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { DEFAULT_BUDGET } from '../../../src/dataset';
import { ObjectFolder } from '../../../tools/objectFolder';
import { REPORT_YEARS, timelineReport, TimelineReportError } from '../../../tools/timelineReport';
import { buildRichObject, installRichSpectra, kimonoRichSpec, RICH_PIXEL_MM, RichWorld, writeRichObject } from '../../../tools/demo/richWorld';
import { demoObjectDir } from '../spectral-timeline/demoObjects';

const repo = fileURLToPath(new URL('../../../', import.meta.url));
let temp: string;

async function report(folder: string) {
  const file = join(folder, 'object.json');
  return timelineReport(file, await ObjectFolder.open(folder, 2 ** 31), DEFAULT_BUDGET);
}

beforeAll(() => {
  temp = mkdtempSync(join(tmpdir(), 'fadeatlas-cli-timeline-'));
});
afterAll(() => {
  if (temp) rmSync(temp, { recursive: true, force: true });
});

describe('fadeatlas timeline', () => {
  it.each(['kimono', 'dress'] as const)('the demo %s: areas, its dyes and kinetics, today, made, four predictions inside their bands', async (id) => {
    const r = await report(demoObjectDir(id));
    expect(r.mixing.mixing).toBe('areal');
    expect(r.mixing.arealSeriesRmse!).toBeLessThan(r.mixing.ksSeriesRmse!);
    expect(r.dyes.map((d) => d.id).sort()).toEqual(id === 'kimono' ? ['indigo', 'yellow'] : ['turquoise']);
    expect(r.todayDoseLuxHours).toBeGreaterThan(0);
    expect(r.madeFrom.kind).toBe('protected');
    expect(r.predictions.map((p) => p.years)).toEqual([...REPORT_YEARS]);
    for (const p of r.predictions) {
      expect(p.lower).toBeLessThanOrEqual(p.deltaE00 + 1e-9);
      expect(p.upper).toBeGreaterThanOrEqual(p.deltaE00 - 1e-9);
    }
    // Fading goes on: each later prediction is a larger change from today.
    for (let i = 1; i < r.predictions.length; i++) expect(r.predictions[i].deltaE00).toBeGreaterThan(r.predictions[i - 1].deltaE00);
  });

  it('the demo kimono with the rich world\'s spectra: Kubelka-Munk, both dyes, a change product', async () => {
    const folder = join(temp, 'kimono-rich');
    cpSync(demoObjectDir('kimono'), folder, { recursive: true });
    const rich = join(temp, 'rich');
    writeRichObject(buildRichObject(new RichWorld(kimonoRichSpec()), RICH_PIXEL_MM), rich);
    installRichSpectra(folder, rich, 'kimono-rich');
    const r = await report(folder);
    expect(r.id).toBe('kimono-rich');
    expect(r.mixing.mixing).toBe('ks');
    expect(r.mixing.ksSeriesRmse!).toBeLessThan(0.25 * r.mixing.arealSeriesRmse!);
    expect(r.changeProduct).toBe(true);
    expect(r.dyes.map((d) => d.id).sort()).toEqual(['indigo', 'yellow']);
  }, 60_000);

  it('an object without spectral evidence is refused by name', async () => {
    const folder = join(temp, 'no-hsi');
    cpSync(demoObjectDir('dress'), folder, { recursive: true });
    const manifest = JSON.parse(readFileSync(join(folder, 'object.json'), 'utf8'));
    delete manifest.hyperspectral;
    for (const r of manifest.regions) delete r.hyperspectral;
    writeFileSync(join(folder, 'object.json'), JSON.stringify(manifest));
    await expect(report(folder)).rejects.toThrow(TimelineReportError);
    await expect(report(folder)).rejects.toThrow(/no fugitive region names both spectra and a hyperspectral detail/);
  });

  it('as a user runs it: lines on stderr, one JSON object on stdout with --json, exit 0', async () => {
    const { code, stdout, stderr } = await new Promise<{ code: number; stdout: string; stderr: string }>((ok) => {
      execFile(join(repo, 'node_modules/.bin/tsx'), ['tools/cli.ts', 'timeline', demoObjectDir('dress'), '--json'], { cwd: repo, timeout: 120_000 }, (error, out, err) => {
        ok({ code: error ? (typeof error.code === 'number' ? error.code : -1) : 0, stdout: String(out), stderr: String(err) });
      });
    });
    expect(code, stderr).toBe(0);
    expect(stderr).toMatch(/dyes read as areas of fibre states side by side/);
    expect(stderr).toMatch(/\+100 y \d+\.\d\d \(/);
    const parsed = JSON.parse(stdout);
    expect(parsed.id).toBe('dress');
    expect(parsed.predictions).toHaveLength(4);
  }, 120_000);
});
