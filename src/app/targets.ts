// The evidence an open object offers the renderer: the mockup each region takes at a time on the
// timeline (by light dose), the reference photos' region statistics (white-balanced from their
// grey patches), and the spectral model's target colour at time t when the object has one.
import { doseFromDisplay, equivalentDose, type DisplayConditions } from '../spectral';
import type { ObjectManifest } from '../dataset';
import type { LabStats } from '../render/colourTransfer';
import type { MockupEntry, ObjectScene } from '../render/objectScene';
import type { TargetProvider } from '../render/appearance';
import { photoRegionStats } from '../render/referencePhoto';
import { fetchBytes, decodeImage, toRgba8 } from '../render/imagePixels';
import type { LightSetting } from './api';

export const DEFAULT_DISPLAY: DisplayConditions = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };

/** What the spectral pipeline gives the app (src/spectral/timeline, wired in spectralEvidence.ts). */
export interface SpectralEvidence {
  /** The object's equivalent light dose today, lux-hours. */
  todayDoseLuxHours: number;
  /** Target statistics of region `regionIndex` at `tYears`, or null where the model has no detail for it. */
  statsAt(regionIndex: number, tYears: number, light: LightSetting): LabStats | null;
}

export function displayOf(manifest: ObjectManifest): DisplayConditions {
  return manifest.ageing?.display ?? DEFAULT_DISPLAY;
}

/** The light dose an aged mockup stands for, lux-hours (null when the object states no ageing basis). */
export function mockupDose(manifest: ObjectManifest, ageingHours: number): number | null {
  const a = manifest.ageing;
  if (!a) return null;
  if (a.illuminanceLux !== undefined) return equivalentDose({ illuminanceLux: a.illuminanceLux }, ageingHours);
  if (a.equivalence) return equivalentDose({ hours: a.equivalence.hours, displayYears: a.equivalence.displayYears }, ageingHours, displayOf(manifest));
  return null;
}

export async function loadPhotoStats(scene: ObjectScene): Promise<Map<string, LabStats>> {
  const out = new Map<string, LabStats>();
  await Promise.all(
    (scene.manifest.photos ?? []).map(async (photo, i) => {
      try {
        // Archive photos are often JPEG: the same decoder as the mockup maps reads every format.
        const image = await decodeImage(await fetchBytes(new URL(photo.path, scene.baseUrl).href), photo.path, true);
        const rgba = toRgba8(image);
        out.set(photo.id, photoRegionStats(rgba, image.width, image.height, photo.region, photo.greyPatch));
      } catch (e) {
        throw new Error(`photos[${i}].path (${photo.path}): ${(e as Error).message}`);
      }
    }),
  );
  return out;
}

export function createTargets(
  scene: ObjectScene,
  photoStats: Map<string, LabStats>,
  spectral: SpectralEvidence | null,
  display: () => DisplayConditions,
): TargetProvider {
  const manifest = scene.manifest;
  const regions = manifest.regions ?? [];
  const mockupsOf = (regionIndex: number): MockupEntry[] => {
    const ids = regions[regionIndex]?.mockups ?? [];
    return scene.mockups.filter((m) => ids.includes(m.spec.id));
  };
  return {
    spectral: (regionIndex, tYears, light) => spectral?.statsAt(regionIndex, tYears, light) ?? null,
    reference: (photoId, regionIndex) => {
      const photo = manifest.photos?.find((p) => p.id === photoId);
      if (!photo) return null;
      // A photo shows one region (its regionId, or the first fugitive one).
      const shown = photo.regionId ?? regions.find((r) => r.fugitive !== false)?.id;
      return regions[regionIndex]?.id === shown ? photoStats.get(photoId) ?? null : null;
    },
    mockupAt: (regionIndex, tYears) => {
      const candidates = mockupsOf(regionIndex);
      if (!candidates.length) return null;
      const byAge = [...candidates].sort((a, b) => a.spec.ageingHours - b.spec.ageingHours);
      const today = spectral?.todayDoseLuxHours;
      const doses = byAge.map((m) => mockupDose(manifest, m.spec.ageingHours));
      if (today === undefined || doses.some((d) => d === null)) {
        // Without a dose for today: the unaged swatch for the past and today, the most aged after.
        return tYears <= 0 ? byAge[0] : byAge[byAge.length - 1];
      }
      const dose = Math.max(0, today + doseFromDisplay(display(), tYears));
      let best = 0;
      for (let i = 1; i < byAge.length; i++) if (Math.abs(doses[i]! - dose) < Math.abs(doses[best]! - dose)) best = i;
      return byAge[best];
    },
  };
}
