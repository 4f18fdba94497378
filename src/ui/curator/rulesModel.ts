// The curator's editable copy of an object's segmentation rules (regions[].rule.boxes and priority),
// and the edited manifest written back from it; the panel edits this, never the open manifest.
import type { ObjectManifest } from '../../dataset';
import type { HsvBox, RegionRule } from '../../segmentation';

export interface EditableRegion {
  id: string;
  label: string;
  priority: number;
  boxes: HsvBox[];
}

const copyBox = (b: HsvBox): HsvBox => ({ h: [b.h[0], b.h[1]], s: [b.s[0], b.s[1]], v: [b.v[0], b.v[1]] });

export function editableRegions(manifest: ObjectManifest): EditableRegion[] {
  return (manifest.regions ?? []).map((r) => ({
    id: r.id,
    label: r.label ?? r.id,
    priority: r.priority ?? 0,
    boxes: r.rule.boxes.map(copyBox),
  }));
}

export function regionRules(regions: readonly EditableRegion[]): RegionRule[] {
  return regions.map((r) => ({ id: r.id, priority: r.priority, boxes: r.boxes.map(copyBox) }));
}

/** The manifest with each region's boxes and priority replaced by the edited ones (matched by id). */
export function manifestWithRules(manifest: ObjectManifest, regions: readonly EditableRegion[]): ObjectManifest {
  const byId = new Map(regions.map((r) => [r.id, r]));
  return {
    ...manifest,
    regions: (manifest.regions ?? []).map((r) => {
      const e = byId.get(r.id);
      return e ? { ...r, priority: e.priority, rule: { ...r.rule, boxes: e.boxes.map(copyBox) } } : r;
    }),
  };
}
