// Decodes the point tracks of report/track_codec.h: a zlib stream of LEB128 varints, sample codes
// point-major, then zigzag differences of the quantised positions per point and axis over the
// frames where the point is present. Inflated by fflate (8 KB): in one call on the whole buffer it
// is several times faster here than the browser's DecompressionStream with its chunked streams.
import { unzlibSync } from 'fflate';
import { decodeBytes } from './data.js';

function inflate(base64) {
  return unzlibSync(decodeBytes(base64));
}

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

// Returns { positions: Float32Array frames*points*3 (NaN missing), residuals: Float32Array
// frames*points (-1 missing, 0 filled, mm) or null }. Throws when the checksum does not match.
export function decodeTracks(tracks, { withResiduals, step, residualStep }) {
  const { frames, points } = tracks;
  const positions = new Float32Array(frames * points * 3).fill(NaN);
  const residuals = withResiduals ? new Float32Array(frames * points).fill(-1) : null;
  if (!frames || !points) return { positions, residuals };
  const start = performance.now();
  const raw = inflate(tracks.data);
  const timings = window.__hamiltonTimings || {};
  timings.inflate_ms = Math.round((timings.inflate_ms || 0) + performance.now() - start);
  const values = new Int32Array(frames);  // varints of a track fit: codes and zigzag deltas < 2^31
  let at = 0;
  const present = new Uint8Array(frames * points);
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
  if (at !== raw.length || checksum !== tracks.checksum)
    throw new Error(`point tracks decode wrongly (checksum ${checksum}, expected ${tracks.checksum}; ${at} of ${raw.length} bytes read)`);
  return { positions, residuals };
}
