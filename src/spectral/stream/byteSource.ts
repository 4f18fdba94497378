// Random access to a cube's bytes without holding the file: a browser File/Blob, a Node file
// (fs.openAsBlob gives a Blob backed by the file, or any object with `read`), or bytes in memory.
// Streaming readers ask only for the ranges of the block they are decoding.

export interface ByteSource {
  /** Total length in bytes, known before anything is read (a lying header is refused from it). */
  readonly size: number;
  /** Exactly `length` bytes from `offset`, in a fresh buffer starting at byte 0 (so aligned). */
  read(offset: number, length: number): Promise<Uint8Array>;
}

function checkRange(size: number, offset: number, length: number): void {
  if (!(offset >= 0 && length >= 0 && offset + length <= size)) {
    throw new RangeError(`read of ${length} bytes at ${offset} is outside the ${size}-byte source`);
  }
}

/** A File or Blob: each read is a slice, so the browser (or Node) reads only that range. */
export function blobSource(blob: Blob): ByteSource {
  return {
    size: blob.size,
    async read(offset, length) {
      checkRange(blob.size, offset, length);
      const bytes = new Uint8Array(await blob.slice(offset, offset + length).arrayBuffer());
      if (bytes.length !== length) throw new RangeError(`read ${bytes.length} of ${length} bytes at ${offset}: the file changed while being read`);
      return bytes;
    },
  };
}

/** Bytes already in memory (tests, small cubes): reads are copies, as a file's would be. */
export function bytesSource(data: Uint8Array): ByteSource {
  return {
    size: data.byteLength,
    async read(offset, length) {
      checkRange(data.byteLength, offset, length);
      return data.slice(offset, offset + length);
    },
  };
}
