// Worker entry point: the atlas segmentation (src/segmentation, the same code the bake CLI runs).
import { segmentAtlasSync, type RegionRule } from '../segmentation';
import { serveJobs } from './protocol';

export interface SegmentationJob {
  rgba: Uint8Array;
  width: number;
  height: number;
  rules: RegionRule[];
  uvs: Float32Array;
  indices: Uint32Array;
  openRadius: number;
  closeRadius: number;
  minComponentTexels: number;
  maxHoleTexels: number;
  gutterPx: number;
}

export interface SegmentationJobResult {
  labels: Uint8Array;
  width: number;
  height: number;
}

serveJobs<SegmentationJob, SegmentationJobResult>(self as unknown as Parameters<typeof serveJobs>[0], (job, progress) => {
  const result = segmentAtlasSync(job.rgba, job.width, job.height, {
    rules: job.rules,
    openRadius: job.openRadius,
    closeRadius: job.closeRadius,
    minComponentTexels: job.minComponentTexels,
    maxHoleTexels: job.maxHoleTexels,
    uv: { uvs: job.uvs, indices: job.indices },
    gutterPx: job.gutterPx,
    onProgress: (f: number, stage?: string) => progress(f, stage),
  });
  return { result: { labels: result.labels, width: result.width, height: result.height }, transfer: [result.labels.buffer] };
});
