// A mip-mapped tile pyramid written as rows arrive: each level keeps one strip of `tile` rows of
// its maps (Float32, `channels` values per pixel); a full strip is cut into tiles and averaged 2x2
// into the next level. Memory is about 2 x width x tile x channels floats whatever the height, so
// a map of any size is tiled without ever being held whole.

export interface PyramidLevel {
  level: number;
  width: number;
  height: number;
  columns: number;
  rows: number;
}

/** Receives one tile of one level: `values` is w x h x channels, pixel-major, only valid during the call. */
export type TileSink = (level: number, tx: number, ty: number, w: number, h: number, values: Float32Array) => Promise<void>;

/** Level 0 is full size; each next halves (rounding up) until the whole map fits in one tile. */
export function pyramidLevels(width: number, height: number, tile: number): PyramidLevel[] {
  const levels: PyramidLevel[] = [];
  for (let level = 0, w = width, h = height; ; level++, w = Math.ceil(w / 2), h = Math.ceil(h / 2)) {
    levels.push({ level, width: w, height: h, columns: Math.ceil(w / tile), rows: Math.ceil(h / tile) });
    if (w <= tile && h <= tile) return levels;
  }
}

interface Strip {
  info: PyramidLevel;
  buffer: Float32Array;
  /** Rows held in the buffer. */
  filled: number;
  /** Level row of the buffer's first row. */
  y0: number;
}

export class TilePyramid {
  readonly levels: PyramidLevel[];
  private readonly strips: Strip[];
  private tileBuffer: Float32Array;

  constructor(
    readonly width: number,
    readonly height: number,
    readonly channels: number,
    readonly tile: number,
    private readonly sink: TileSink,
  ) {
    if (tile % 2 !== 0) throw new Error('the tile size must be even (row pairs never straddle a strip)');
    this.levels = pyramidLevels(width, height, tile);
    this.strips = this.levels.map((info) => ({ info, buffer: new Float32Array(info.width * tile * channels), filled: 0, y0: 0 }));
    this.tileBuffer = new Float32Array(tile * tile * channels);
  }

  /** Floats held by the strips: the pyramid's memory, independent of the map's height. */
  get heldFloats(): number {
    return this.strips.reduce((s, strip) => s + strip.buffer.length, 0) + this.tileBuffer.length;
  }

  /** The next `lines` rows of level 0 (lines x width x channels), in order from the top. */
  push(rows: Float32Array, lines: number): Promise<void> {
    return this.pushLevel(0, rows, lines);
  }

  private async pushLevel(level: number, rows: Float32Array, lines: number): Promise<void> {
    const strip = this.strips[level];
    const rowFloats = strip.info.width * this.channels;
    let r = 0;
    while (r < lines) {
      const take = Math.min(lines - r, this.tile - strip.filled);
      strip.buffer.set(rows.subarray(r * rowFloats, (r + take) * rowFloats), strip.filled * rowFloats);
      strip.filled += take;
      r += take;
      if (strip.filled === this.tile || strip.y0 + strip.filled === strip.info.height) await this.flush(level);
    }
  }

  private async flush(level: number): Promise<void> {
    const strip = this.strips[level];
    const { width } = strip.info;
    const C = this.channels;
    const h = strip.filled;
    const ty = strip.y0 / this.tile;
    for (let tx = 0; tx * this.tile < width; tx++) {
      const x0 = tx * this.tile;
      const w = Math.min(this.tile, width - x0);
      const out = this.tileBuffer.subarray(0, w * h * C);
      for (let y = 0; y < h; y++) out.set(strip.buffer.subarray((y * width + x0) * C, (y * width + x0 + w) * C), y * w * C);
      await this.sink(level, tx, ty, w, h, out);
    }
    if (level + 1 < this.levels.length) {
      // 2x2 box average; at an odd right or bottom edge only the pixels that exist count.
      const nw = this.levels[level + 1].width;
      const nh = Math.ceil(h / 2);
      const down = new Float32Array(nw * nh * C);
      for (let y = 0; y < nh; y++) {
        const ya = 2 * y;
        const yb = Math.min(2 * y + 1, h - 1);
        for (let x = 0; x < nw; x++) {
          const xa = 2 * x;
          const xb = Math.min(2 * x + 1, width - 1);
          const n = (ya === yb ? 1 : 2) * (xa === xb ? 1 : 2);
          for (let c = 0; c < C; c++) {
            let s = strip.buffer[(ya * width + xa) * C + c];
            if (xb !== xa) s += strip.buffer[(ya * width + xb) * C + c];
            if (yb !== ya) {
              s += strip.buffer[(yb * width + xa) * C + c];
              if (xb !== xa) s += strip.buffer[(yb * width + xb) * C + c];
            }
            down[(y * nw + x) * C + c] = s / n;
          }
        }
      }
      strip.y0 += h;
      strip.filled = 0;
      await this.pushLevel(level + 1, down, nh);
    } else {
      strip.y0 += h;
      strip.filled = 0;
    }
  }
}
