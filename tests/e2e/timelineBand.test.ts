// The timeline shows its uncertainty: on the kimono (spectral evidence) the strip above the slider
// draws the predicted change with its band, the value label reads ΔE00 with its ± at a future
// time and says "extrapolated" beyond the last aged mockup, "made" names its evidence, and the
// about panel states reciprocity and the kinetics. One page, a small canvas.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 720, height: 480 } });

describe('timeline band (kimono)', () => {
  it('draws the band, reads ΔE00 ± and marks extrapolation; about states reciprocity', async () => {
    const page = await chromium.open('object=kimono');
    const read = await page.evaluate(() => {
      const slider = document.querySelector<HTMLInputElement>('#timeline')!;
      const label = (years: number): string => {
        slider.value = String(years);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        // The output keeps the time alone (the compare labels repeat it); the change is on its own line.
        const time = document.querySelector('.timeline output')!.textContent ?? '';
        const predicted = document.querySelector<HTMLElement>('.timeline .predicted')!;
        return predicted.hidden ? time : `${time}: ${predicted.textContent}`;
      };
      const svg = document.querySelector<SVGSVGElement>('.timeline svg.curve')!;
      const shade = document.querySelector<HTMLElement>('.timeline .extrapolated')!;
      const max = Number(slider.max);
      return {
        curveShown: svg && getComputedStyle(svg).display !== 'none',
        bandPath: svg?.querySelector('.band')?.getAttribute('d') ?? '',
        linePath: svg?.querySelector('.line')?.getAttribute('d') ?? '',
        shadeShown: !shade.hidden,
        today: label(0),
        nearFuture: label(Math.min(1, max / 10)),
        farFuture: label(max),
        madeFrom: document.querySelector('.timeline .made-from')?.textContent ?? '',
        about: [...document.querySelectorAll('.about .model-note')].map((p) => p.textContent ?? ''),
      };
    });
    console.log(`[timelineBand] today "${read.today}"; near "${read.nearFuture}"; far "${read.farFuture}"; ${read.madeFrom}`);
    expect(read.curveShown).toBe(true);
    // A closed band (upper edge, then lower edge back) and a line, each over every sample.
    expect(read.bandPath).toMatch(/^M[\d.,L-]+Z$/);
    expect(read.linePath.split('L').length).toBeGreaterThan(50);
    expect(read.today).toBe('today');
    const delta = /ΔE00 (\d+\.\d) ± (\d+\.\d) vs today \(95 %: (\d+\.\d)–(\d+\.\d)\)/;
    const far = read.farFuture.match(delta);
    expect(far, read.farFuture).not.toBeNull();
    const [mid, , lo, hi] = far!.slice(1).map(Number);
    expect(mid).toBeGreaterThan(1);
    expect(lo).toBeLessThanOrEqual(mid);
    expect(hi).toBeGreaterThanOrEqual(mid);
    expect(read.nearFuture).toMatch(delta);
    // The kimono's today lies past its last aged mockup: the whole future is extrapolated.
    expect(read.shadeShown).toBe(true);
    expect(read.farFuture).toMatch(/\(extrapolated\)$/);
    expect(read.madeFrom).toMatch(/light-protected evidence: the hyperspectral detail "detail"/);
    expect(read.about.join(' ')).toMatch(/reciprocity/);
    // The demo world (richer than the app's model) mixes dyes inside the fibre, and about says the
    // timeline reads it so, and why.
    expect(read.about.join(' ')).toMatch(/read as concentrations inside the fibre .*better than areas of dyed and undyed fibre \(reflectance RMSE [0-9.e-]+ against [0-9.e-]+\)/);
    // Its yellow and indigo disagree about the dose, and about says which one placed today.
    expect(read.about.join(' ')).toMatch(/The dyes disagree about the light the object has had \(yellow [0-9.]+ Mlx h, indigo [0-9.]+ Mlx h\).*by indigo alone/);
    expect(read.about.join(' ')).toMatch(/yellow: (first-order|stretched|power), indigo: (first-order|stretched|power)|indigo: (first-order|stretched|power), yellow/);
    await page.context().close();
  });
});
