// The point tracks of report/track_codec.h, every frame, decoded chunk by chunk: each chunk is a zlib
// stream of LEB128 varints (sample codes point-major, then zigzag differences of the quantised
// positions per point and axis over the frames where the point is present). The first chunk is
// decoded before the 3D view shows, the others in the background or when a frame needs them.
// Inflated by fflate (8 KB): on a whole buffer it is several times faster here than the browser's
// DecompressionStream with its chunked streams.
import { unzlibSync } from 'fflate';
import { decodeBytes } from './data.js';

// Reads `count` varints from raw[at...] into out[0..count); returns the new position. One-byte
// values (nearly all of them) take the fast path.
function readVarints(raw, at, count, out) {
  for (let i = 0; i < count; ++i) {
    let byte = raw[at++];
    if (byte < 0x80) {
      out[i] = byte;
      continue;
    }
    let value = byte & 0x7f;
    let scale = 128;
    do {
      byte = raw[at++];
      value += (byte & 0x7f) * scale;
      scale *= 128;
    } while (byte >= 0x80);
    out[i] = value;
  }
  return at;
}

// Decodes one chunk of `frames` frames into `positions` (frames*points*3) and `residuals`
// (frames*points, or null). Throws when the checksum does not match.
function decodeChunk(chunk, points, positions, residuals, { step, residualStep }) {
  const { frames } = chunk;
  const start = performance.now();
  const raw = unzlibSync(decodeBytes(chunk.data));
  const timings = window.__hamiltonTimings || {};
  timings.inflate_ms = Math.round((timings.inflate_ms || 0) + performance.now() - start);
  positions.fill(NaN);
  if (residuals) residuals.fill(-1);
  const values = new Int32Array(frames);  // codes and zigzag deltas of a track fit in 31 bits
  const present = new Uint8Array(frames * points);
  let at = 0;
  for (let p = 0; p < points; ++p) {
    at = readVarints(raw, at, frames, values);
    for (let f = 0; f < frames; ++f) {
      const code = values[f];
      if (!code) continue;
      present[p * frames + f] = 1;
      if (residuals) residuals[f * points + p] = code === 1 ? 0 : (code - 1.5) * residualStep;
    }
  }
  let checksum = 0;
  for (let p = 0; p < points; ++p) {
    let count = 0;
    for (let f = 0; f < frames; ++f) count += present[p * frames + f];
    for (let k = 0; k < 3; ++k) {
      at = readVarints(raw, at, count, values);
      let q = 0;
      let i = 0;
      for (let f = 0; f < frames; ++f) {
        if (!present[p * frames + f]) continue;
        const u = values[i++];
        q += (u >>> 1) ^ -(u & 1);
        checksum += q;
        positions[(f * points + p) * 3 + k] = q * step;
      }
    }
  }
  if (at !== raw.length || checksum !== chunk.checksum)
    throw new Error(`point tracks decode wrongly (checksum ${checksum}, expected ${chunk.checksum}; ${at} of ${raw.length} bytes read)`);
}

export class Tracks {
  // `spec`: { frames, points, chunk_frames, chunks: [{ frames, checksum, data }] } from the page.
  constructor(spec, withResiduals, codec) {
    this.spec = spec;
    this.codec = codec;
    this.points = spec.points;
    this.frames = spec.frames;
    // Filled (NaN, -1 where missing) chunk by chunk as they are decoded.
    this.positions = new Float32Array(spec.frames * spec.points * 3);
    this.residuals = withResiduals ? new Float32Array(spec.frames * spec.points) : null;
    this.decoded = new Uint8Array(spec.chunks.length);
  }

  decode(c) {
    if (this.decoded[c]) return;
    const first = c * this.spec.chunk_frames;
    const { frames } = this.spec.chunks[c];
    const n = this.points;
    decodeChunk(this.spec.chunks[c], n,
      this.positions.subarray(first * n * 3, (first + frames) * n * 3),
      this.residuals && this.residuals.subarray(first * n, (first + frames) * n), this.codec);
    this.decoded[c] = 1;
  }

  // Makes frame f available.
  ensure(f) {
    if (f >= 0 && f < this.frames) this.decode(Math.floor(f / this.spec.chunk_frames));
  }

  ensureAll() {
    for (let c = 0; c < this.decoded.length; ++c) this.decode(c);
  }

  // Decodes the next chunk not yet decoded; false when all are.
  decodeNext() {
    const c = this.decoded.indexOf(0);
    if (c < 0) return false;
    this.decode(c);
    return true;
  }
}
