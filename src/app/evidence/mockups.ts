// Mockup evidence: the swatches dyed like the object and aged in steps. The scene uploads their
// maps as texture arrays; this plug-in picks, for each region and time, the swatch whose light
// dose is nearest the object's dose at that time.
import { doseFromDisplay, equivalentDose } from '../../spectral';
import { displayOf, type ObjectManifest } from '../../dataset';
import type { MockupEntry } from '../../render/objectScene';
import type { EvidencePlugin } from './types';

export interface MockupEvidence {
  mockups: readonly MockupEntry[];
}

/** The light dose an aged mockup stands for, lux-hours (null when the object states no ageing basis). */
export function mockupDose(manifest: ObjectManifest, ageingHours: number): number | null {
  const a = manifest.ageing;
  if (!a) return null;
  if (a.illuminanceLux !== undefined) return equivalentDose({ illuminanceLux: a.illuminanceLux }, ageingHours);
  if (a.equivalence) return equivalentDose({ hours: a.equivalence.hours, displayYears: a.equivalence.displayYears }, ageingHours, displayOf(manifest));
  return null;
}

export const mockupEvidence: EvidencePlugin<MockupEvidence> = {
  kind: 'mockups',
  // The maps themselves are GPU textures the scene loads with the mesh; nothing more to read.
  load: async (source) => {
    const scene = await source.scene;
    return { evidence: scene.mockups.length ? { mockups: scene.mockups } : null, notes: [] };
  },
  target: (evidence, { scene, display, todayDoseLuxHours }) => {
    const manifest = scene.manifest;
    return {
      mockupAt: (regionIndex, tYears) => {
        const ids = manifest.regions?.[regionIndex]?.mockups ?? [];
        const candidates = evidence.mockups.filter((m) => ids.includes(m.spec.id));
        if (!candidates.length) return null;
        const byAge = [...candidates].sort((a, b) => a.spec.ageingHours - b.spec.ageingHours);
        const doses = byAge.map((m) => mockupDose(manifest, m.spec.ageingHours));
        if (todayDoseLuxHours === undefined || doses.some((d) => d === null)) {
          // Without a dose for today: the unaged swatch for the past and today, the most aged after.
          return tYears <= 0 ? byAge[0] : byAge[byAge.length - 1];
        }
        const dose = Math.max(0, todayDoseLuxHours + doseFromDisplay(display(), tYears));
        let best = 0;
        for (let i = 1; i < byAge.length; i++) if (Math.abs(doses[i]! - dose) < Math.abs(doses[best]! - dose)) best = i;
        return byAge[best];
      },
    };
  },
};
