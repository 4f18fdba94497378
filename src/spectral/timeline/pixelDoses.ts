// Each pixel's own equivalent dose today: its dyes' amounts against the unfaded amounts, placed on
// the dye curves like the object's (and never above the object's dose). A protected pixel has a
// smaller dose, so restoring stops at its own "as made" instead of overshooting it. Pixels are
// grouped on a grid of doses so one call builds one small matrix per group, not per pixel.
import { doseForSurvival } from './dyeFadingCurve';
import type { PixelDoses, SpectralModel } from './modelTypes';

export type { PixelDoses } from './modelTypes';

/** Dose groups between 0 and today's dose, inclusive: a pixel's dose is rounded by at most 1/256 of it. */
export const DOSE_GROUPS = 129;


type PixelDoseInput = Pick<SpectralModel, 'dyeIds' | 'dyes' | 'pixelDyeAmounts' | 'regionPixels' | 'unfadedAmounts' | 'todayDoseLuxHours' | 'today'>;

export function computePixelDoses(model: PixelDoseInput): PixelDoses {
  const { dyes, pixelDyeAmounts, unfadedAmounts, todayDoseLuxHours } = model;
  const dyeCount = dyes.length;
  const pixels = pixelDyeAmounts.length / dyeCount;
  const weights = Float64Array.from(model.today.perDye, (d) => (d.weight > 0 ? d.weight : 0));
  const doseLuxHours = new Float32Array(pixels);
  const group = new Uint16Array(pixels);
  const groupDoseLuxHours = Float64Array.from({ length: DOSE_GROUPS }, (_, g) => (todayDoseLuxHours * g) / (DOSE_GROUPS - 1));
  for (let p = 0; p < pixels; p++) {
    const o = p * dyeCount;
    let sw = 0;
    let swd = 0;
    for (let d = 0; d < dyeCount; d++) {
      // A pixel without a dye (a resist motif) says nothing about its dose through that dye.
      if (!(weights[d] > 0) || !(pixelDyeAmounts[o + d] > 0.02 * unfadedAmounts[d])) continue;
      const dose = Math.min(todayDoseLuxHours, doseForSurvival(dyes[d], Math.min(1, pixelDyeAmounts[o + d] / unfadedAmounts[d])));
      sw += weights[d];
      swd += weights[d] * dose;
    }
    const dose = sw > 0 ? swd / sw : todayDoseLuxHours;
    doseLuxHours[p] = dose;
    group[p] = todayDoseLuxHours > 0 ? Math.round((dose / todayDoseLuxHours) * (DOSE_GROUPS - 1)) : 0;
  }
  const regionGroup = Uint16Array.from(model.regionPixels, (p) => group[p]);
  return { doseLuxHours, group, regionGroup, groupDoseLuxHours };
}
