// Splitting a cube's pixels over workers, and the curator's rules written back into a manifest.
import { describe, expect, it } from 'vitest';
import { pixelSlices } from '../../../src/ui/curator/unmixRunner';
import { editableRegions, manifestWithFugitive, manifestWithRules } from '../../../src/ui/curator/rulesModel';
import { validateObject, type ObjectManifest } from '../../../src/dataset';

describe('pixelSlices', () => {
  it('covers every pixel once, in contiguous nearly equal slices', () => {
    for (const [pixels, parts] of [[14144, 4], [10, 3], [3, 4], [1, 1]] as const) {
      const s = pixelSlices(pixels, parts);
      expect(s[0][0]).toBe(0);
      expect(s[s.length - 1][1]).toBe(pixels);
      for (let i = 1; i < s.length; i++) expect(s[i][0]).toBe(s[i - 1][1]);
      const sizes = s.map(([a, b]) => b - a);
      expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
      expect(s.length).toBe(Math.min(parts, pixels));
    }
  });
});

describe('manifestWithRules', () => {
  const manifest = {
    format: 'fadeatlas/1',
    id: 'x',
    title: 'X',
    model: { gltf: 'model.glb', metresPerUnit: 1, atlas: { path: 'atlas.png', widthPx: 16, heightPx: 16 } },
    regions: [
      { id: 'a', label: 'A', priority: 1, rule: { boxes: [{ h: [10, 20], s: [0, 1], v: [0, 1] }] } },
      { id: 'b', rule: { boxes: [{ h: [30, 40], s: [0, 1], v: [0, 1] }] } },
    ],
  } as unknown as ObjectManifest;

  it('replaces the edited boxes and priorities, keeps everything else, and still validates', () => {
    const regions = editableRegions(manifest);
    regions[0].boxes.push({ h: [350, 5], s: [0.2, 0.4], v: [0.3, 0.9] });
    regions[1].priority = 3;
    const out = manifestWithRules(manifest, regions);
    expect(out.regions![0].rule.boxes).toEqual([{ h: [10, 20], s: [0, 1], v: [0, 1] }, { h: [350, 5], s: [0.2, 0.4], v: [0.3, 0.9] }]);
    expect(out.regions![1].priority).toBe(3);
    expect(out.regions![0].label).toBe('A');
    // The editable copy is not the manifest's own arrays.
    expect(manifest.regions![0].rule.boxes).toHaveLength(1);
    const v = validateObject(JSON.parse(JSON.stringify(out)));
    expect(v.ok, JSON.stringify(!v.ok && v.problems)).toBe(true);
    // An unchanged fugitive flag keeps its spelling (absent stays absent).
    expect('fugitive' in out.regions![0]).toBe(false);
  });

  it('writes a changed fugitive flag, and only a changed one', () => {
    const regions = editableRegions(manifest);
    expect(regions.map((r) => r.fugitive)).toEqual([true, true]); // absent: fugitive
    regions[1].fugitive = false;
    const out = manifestWithRules(manifest, regions);
    expect(out.regions![1].fugitive).toBe(false);
    expect('fugitive' in out.regions![0]).toBe(false);
    const back = editableRegions(out);
    back[1].fugitive = true;
    expect(manifestWithRules(out, back).regions![1].fugitive).toBe(true);
  });

  it('the fugitive checkbox sets the flag alone: box edits not yet applied stay out of the manifest', () => {
    const regions = editableRegions(manifest);
    regions[0].boxes.push({ h: [100, 120], s: [0, 1], v: [0, 1] }); // edited, not applied
    const out = manifestWithFugitive(manifest, 'a', false);
    expect(out.regions![0].fugitive).toBe(false);
    expect(out.regions![0].rule.boxes).toEqual(manifest.regions![0].rule.boxes);
    expect(out.regions![1]).toBe(manifest.regions![1]);
  });
});
