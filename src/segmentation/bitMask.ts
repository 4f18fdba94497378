// Binary masks packed 32 texels to a word, so morphology works on whole words (32 texels per
// bitwise operation) instead of bytes: the clean-up of a 4096 x 4096 atlas stays within budget.
// Bit b of word j in row y is texel (32 j + b, y); bits past `width` in a row's last word are 0.

export interface BitMask {
  readonly width: number;
  readonly height: number;
  readonly wordsPerRow: number;
  readonly words: Int32Array;
}

export function createBitMask(width: number, height: number): BitMask {
  const wordsPerRow = (width + 31) >>> 5;
  return { width, height, wordsPerRow, words: new Int32Array(wordsPerRow * height) };
}

/** Bits of a row's last word that lie past `width` (0 when width is a multiple of 32). */
export function tailBits(width: number): number {
  const r = width & 31;
  return r === 0 ? 0 : -1 << r;
}

/** Sets (`on`) or clears the bits past `width` in every row. */
export function setTailBits(words: Int32Array, width: number, height: number, on: boolean): void {
  const tail = tailBits(width);
  if (tail === 0) return;
  const wpr = (width + 31) >>> 5;
  for (let y = 0, j = wpr - 1; y < height; y++, j += wpr) {
    words[j] = on ? words[j] | tail : words[j] & ~tail;
  }
}

/** Packs a mask (non-zero = set; bytes, or non-negative ids such as chart ids) into bits. */
export function packMask(mask: ArrayLike<number>, width: number, height: number, out?: BitMask): BitMask {
  const bm = out ?? createBitMask(width, height);
  const { wordsPerRow, words } = bm;
  for (let y = 0, w = 0; y < height; y++) {
    const rowOff = y * width;
    for (let j = 0; j < wordsPerRow; j++) {
      const x0 = j << 5;
      const x1 = Math.min(x0 + 32, width);
      let acc = 0;
      // (-v >>> 31) is 1 for any byte v > 0: branch-free.
      for (let x = x0, bit = 0; x < x1; x++, bit++) acc |= (-mask[rowOff + x] >>> 31) << bit;
      words[w++] = acc;
    }
  }
  return bm;
}

/**
 * Packs every label 1..labelCount of a label image into its own mask in one pass
 * (`result[l - 1]` holds label l).
 */
export function packLabels(labels: Uint8Array, width: number, height: number, labelCount: number): BitMask[] {
  const masks: BitMask[] = [];
  for (let l = 0; l < labelCount; l++) masks.push(createBitMask(width, height));
  const wpr = (width + 31) >>> 5;
  const acc = new Int32Array(256);
  const touched = new Uint8Array(256);
  const seen = new Uint8Array(256);
  for (let y = 0, w = 0; y < height; y++) {
    const rowOff = y * width;
    for (let j = 0; j < wpr; j++, w++) {
      const x0 = j << 5;
      const x1 = Math.min(x0 + 32, width);
      let nTouched = 0;
      for (let x = x0, bit = 0; x < x1; x++, bit++) {
        const l = labels[rowOff + x];
        if (l === 0 || l > labelCount) continue;
        if (seen[l] === 0) { seen[l] = 1; touched[nTouched++] = l; }
        acc[l] |= 1 << bit;
      }
      for (let t = 0; t < nTouched; t++) {
        const l = touched[t];
        masks[l - 1].words[w] = acc[l];
        acc[l] = 0;
        seen[l] = 0;
      }
    }
  }
  return masks;
}

/** Unpacks bits into a byte mask of 0/1. */
export function unpackMask(bm: BitMask, out?: Uint8Array): Uint8Array {
  const { width, height, wordsPerRow, words } = bm;
  const mask = out ?? new Uint8Array(width * height);
  for (let y = 0, w = 0; y < height; y++) {
    const rowOff = y * width;
    for (let j = 0; j < wordsPerRow; j++) {
      const word = words[w++];
      const x0 = j << 5;
      const x1 = Math.min(x0 + 32, width);
      for (let x = x0, bit = 0; x < x1; x++, bit++) mask[rowOff + x] = (word >>> bit) & 1;
    }
  }
  return mask;
}

/** Writes `label` into `labels` at every set bit (other texels untouched). */
export function paintLabel(bm: BitMask, labels: Uint8Array, label: number): void {
  const { width, height, wordsPerRow, words } = bm;
  for (let y = 0; y < height; y++) {
    const rowOff = y * width;
    const w0 = y * wordsPerRow;
    for (let j = 0; j < wordsPerRow; j++) {
      let word = words[w0 + j];
      if (word === 0) continue;
      if (word === -1) {
        // Runs of full words (the inside of a region) as one fill.
        let k = j + 1;
        while (k < wordsPerRow && words[w0 + k] === -1) k++;
        labels.fill(label, rowOff + (j << 5), Math.min(rowOff + width, rowOff + (k << 5)));
        j = k - 1;
        continue;
      }
      const base = rowOff + (j << 5);
      while (word !== 0) {
        const low = word & -word;
        labels[base + 31 - Math.clz32(low)] = label;
        word ^= low;
      }
    }
  }
}

export function countBits(bm: BitMask): number {
  let n = 0;
  const { words } = bm;
  for (let i = 0; i < words.length; i++) {
    let v = words[i];
    v = v - ((v >>> 1) & 0x55555555);
    v = (v & 0x33333333) + ((v >>> 2) & 0x33333333);
    n += (((v + (v >>> 4)) & 0x0f0f0f0f) * 0x01010101) >>> 24;
  }
  return n;
}
