// Worker entry point: decodes an OpenEXR or Radiance HDR map (floatImage.ts: three.js's loaders,
// packed to 8 bits). Their parsers cannot be bounded up front (the header checks catch what is known
// to hang), so they run here, where the page can terminate them after a timeout and stay responsive.
import { serveJobs } from '../workers/protocol';
import { decodeFloatImage, type FloatImageJob, type FloatImageResult } from './floatImage';

export type { FloatImageJob, FloatImageResult } from './floatImage';

serveJobs<FloatImageJob, FloatImageResult>(self as unknown as Parameters<typeof serveJobs>[0], async (job) => {
  const result = await decodeFloatImage(job);
  return { result, transfer: [result.data.buffer] };
});
