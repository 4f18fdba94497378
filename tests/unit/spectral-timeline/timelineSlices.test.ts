// The spectral timeline built in slices (the page's main thread was taken for 0.8-1.1 s in one piece
// by the demo objects' Kubelka-Munk timelines): timelineSteps yields between samples and returns the
// very timeline buildTimeline returns; runInSlices gives the page its thread back whenever a slice
// has used its budget, and only then.
import { describe, expect, it } from 'vitest';
import { runInSlices } from '../../../src/app/evidence/slices';
import { buildSpectralModelFromObject, buildTimeline, timelineSteps } from '../../../src/spectral/timeline';
import { loadDemoObject } from './demoObjects';

describe('the timeline in slices', () => {
  const dress = loadDemoObject('dress');
  const model = buildSpectralModelFromObject(dress.manifest, { spectraCsvTexts: dress.texts, cube: dress.cube });
  const display = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };

  it('timelineSteps yields once per sample (and during the bisection) and returns buildTimeline\'s timeline', () => {
    const steps = timelineSteps(model, display, { sampleCount: 41 });
    let yields = 0;
    let step = steps.next();
    for (; !step.done; step = steps.next()) yields++;
    const whole = buildTimeline(model, display, { sampleCount: 41 });
    expect(step.value).toEqual(whole);
    expect(whole.samples.length).toBeGreaterThanOrEqual(41);
    expect(yields).toBeGreaterThanOrEqual(whole.samples.length);
  });

  it('runInSlices yields only when a slice has spent its budget, and returns the same timeline', async () => {
    let yielded = 0;
    const countingYield = async (): Promise<void> => {
      yielded++;
    };
    // Budget 0: every step ends a slice.
    const every = await runInSlices(timelineSteps(model, display, { sampleCount: 21 }), 0, countingYield);
    expect(every).toEqual(buildTimeline(model, display, { sampleCount: 21 }));
    expect(yielded).toBeGreaterThanOrEqual(every.samples.length);
    // A budget no slice reaches: never.
    yielded = 0;
    await runInSlices(timelineSteps(model, display, { sampleCount: 21 }), 1e9, countingYield);
    expect(yielded).toBe(0);
    // A generator that throws rejects the promise with its error.
    function* failing(): Generator<void, number, void> {
      yield;
      throw new RangeError('bad sample');
    }
    await expect(runInSlices(failing(), 0, countingYield)).rejects.toThrow('bad sample');
  });
});
