// Reference-photo evidence: dated archive photographs of the object, each white-balanced from its
// grey patch (exposure normalised from the card's reflectance) or else from its stated capture
// light, give the CIELAB statistics of the region they show.
import { resolveInsideFolder } from '../../dataset';
import type { LabStats } from '../../render/colourTransfer';
import { photoRegionStats } from '../../render/referencePhoto';
import { fetchBytes, decodeImage, toRgba8 } from '../../render/imagePixels';
import { captureWhiteXyz } from '../../render/material/whiteBalance';
import type { EvidencePlugin } from './types';

export interface PhotoEvidence {
  /** Region statistics per photo id. */
  stats: ReadonlyMap<string, LabStats>;
}

export const photoEvidence: EvidencePlugin<PhotoEvidence> = {
  kind: 'photos',
  // Its own files only: decoded while the scene loads.
  load: async ({ manifest, baseUrl }) => {
    const photos = manifest.photos ?? [];
    if (!photos.length) return { evidence: null, notes: [] };
    const stats = new Map<string, LabStats>();
    await Promise.all(
      photos.map(async (photo, i) => {
        try {
          // Archive photos are often JPEG: the same decoder as the mockup maps reads every format.
          const image = await decodeImage(await fetchBytes(resolveInsideFolder(baseUrl, photo.path, `photos[${i}].path`).href), photo.path, true);
          stats.set(photo.id, photoRegionStats(toRgba8(image), image.width, image.height, photo.region, photo.greyPatch, {
            greyCardReflectance: photo.greyCardReflectance,
            captureWhiteXyz: photo.captureIlluminant ? captureWhiteXyz(photo.captureIlluminant) : undefined,
          }));
        } catch (e) {
          throw new Error(`photos[${i}].path (${photo.path}): ${(e as Error).message}`);
        }
      }),
    );
    return { evidence: { stats }, notes: [] };
  },
  target: (evidence, { scene }) => {
    const manifest = scene.manifest;
    const regions = manifest.regions ?? [];
    return {
      reference: (photoId, regionIndex) => {
        const photo = manifest.photos?.find((p) => p.id === photoId);
        if (!photo) return null;
        // A photo shows one region (its regionId, or the first fugitive one).
        const shown = photo.regionId ?? regions.find((r) => r.fugitive !== false)?.id;
        return regions[regionIndex]?.id === shown ? evidence.stats.get(photoId) ?? null : null;
      },
    };
  },
};
