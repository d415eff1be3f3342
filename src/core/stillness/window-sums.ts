import type { Recording } from '../recording/recording.ts';

/**
 * Windows that hold samples, at most min(windows of the span, samples) of them: a long hole in
 * the data costs nothing (issue 17: two rows 9.9e6 s apart made 1e7 windows, ~1 GB).
 */
export function windowCapacity(spanS: number, W: number, samples: number): number {
  if (samples === 0) return 0;
  const nw = Math.floor(spanS / W) + 1;
  return Number.isFinite(nw) ? Math.min(nw, samples) : samples;
}

/**
 * Per window that holds a finite sample, in time order (slot k): its window number win[k]
 * (⌊(t − startS)/W⌋), first and last sample, count, and Σd, Σd² of each channel (d = value −
 * the window's first value). Returns the number of slots used (≤ windowCapacity).
 *
 * Window by window: the window's end from the timestamps alone, then each channel's sums over
 * it in a loop of its own (one per Float32/Float64 column, from L1 cache), in the same order as
 * the sample-by-sample loop, so the sums are bit-identical to windowSumsPerSample. That is exact
 * only when every sample is finite: a NaN or ±Infinity makes a window's sums non-finite, and
 * then the whole record is done again sample by sample, which skips such samples (measured
 * 8 h × 100 Hz, six channels: ~80 ms sample by sample, see the report of issue 18).
 */
export function windowSums(
  rec: Recording, startS: number, W: number, nw: number,
  first: Int32Array, cnt: Float64Array, last: Int32Array, S: Float64Array, win: Float64Array,
): number {
  const t = rec.timeS;
  const n = t.length;
  const chans = [...rec.gyroDps, ...rec.accMps2]; // S's channel order: gx gy gz ax ay az
  let slot = -1;
  let i = 0;
  while (i < n) {
    // as the per-sample loop: the window of the sample that opens it, clamped to the last
    const w = Math.min(nw - 1, Math.floor((t[i] - startS) / W));
    let edge = w === nw - 1 ? Infinity : startS + (w + 1) * W;
    // a NaN time opens no window sample by sample (t ≥ edge is false): leave it to that loop
    if (Number.isNaN(w)) return windowSumsPerSample(rec, startS, W, nw, first, cnt, last, S, win);
    let j = i + 1;
    while (j < n) {
      if (t[j] >= edge) {
        const w2 = Math.min(nw - 1, Math.floor((t[j] - startS) / W));
        if (w2 !== w) break;
        edge = w2 === nw - 1 ? Infinity : startS + (w2 + 1) * W; // the same window: go on
      }
      j++;
    }
    slot++;
    win[slot] = w;
    first[slot] = i;
    last[slot] = j - 1;
    cnt[slot] = j - i;
    const o = slot * 12;
    for (let c = 0; c < 6; c++) {
      const col = chans[c];
      if (col instanceof Float32Array) blockSums32(col, i, j, S, o + 2 * c);
      else blockSums64(col as Float64Array, i, j, S, o + 2 * c);
      if (!Number.isFinite(S[o + 2 * c] + S[o + 2 * c + 1])) return windowSumsPerSample(rec, startS, W, nw, first, cnt, last, S, win);
    }
    i = j;
  }
  return slot + 1;
}

/** Σd and Σd² (d = c[k] − c[i]) of c[i, j) into S[o], S[o + 1], k in order (as windowSumsPerSample). */
function blockSums32(c: Float32Array, i: number, j: number, S: Float64Array, o: number): void {
  const s0 = c[i];
  let a = 0;
  let q = 0;
  for (let k = i; k < j; k++) {
    const d = c[k] - s0;
    a += d;
    q += d * d;
  }
  S[o] = a;
  S[o + 1] = q;
}

function blockSums64(c: Float64Array, i: number, j: number, S: Float64Array, o: number): void {
  const s0 = c[i];
  let a = 0;
  let q = 0;
  for (let k = i; k < j; k++) {
    const d = c[k] - s0;
    a += d;
    q += d * d;
  }
  S[o] = a;
  S[o + 1] = q;
}

/**
 * The same sums sample by sample, skipping any sample with a NaN or ±Infinity in one of its six
 * channels (the reference for windowSums, and its path for records that hold such samples).
 * Its own small function so that V8 optimizes the hot loop at once.
 */
export function windowSumsPerSample(
  rec: Recording, startS: number, W: number, nw: number,
  first: Int32Array, cnt: Float64Array, last: Int32Array, S: Float64Array, win: Float64Array,
): number {
  const t = rec.timeS;
  const n = t.length;
  const [gx, gy, gz] = rec.gyroDps;
  const [ax, ay, az] = rec.accMps2;
  // Unrolled over the six channels and summed in locals, stored when the window changes: this
  // loop runs once per sample of an 8-hour record.
  let cur = -1;
  let slot = -1;
  let edge = -Infinity;
  let k = 0;
  let s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0; // the window's first sample
  let a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0;
  let q0 = 0, q1 = 0, q2 = 0, q3 = 0, q4 = 0, q5 = 0;
  for (let i = 0; i < n; i++) {
    const v0 = gx[i], v1 = gy[i], v2 = gz[i], v3 = ax[i], v4 = ay[i], v5 = az[i];
    // NaN or ±Infinity in any channel: the sum of the six is not finite
    if (!Number.isFinite(v0 + v1 + v2 + v3 + v4 + v5)) continue;
    // the window index changes only when t passes the current window's end (one division a
    // window, not a sample)
    if (t[i] >= edge) {
      const w = Math.min(nw - 1, Math.floor((t[i] - startS) / W));
      edge = w === nw - 1 ? Infinity : startS + (w + 1) * W;
      if (w !== cur) {
        if (slot >= 0) {
          // (inline, not a closure: captured locals would live in a context and slow the loop 3×)
          const o = slot * 12;
          S[o] = a0; S[o + 1] = q0; S[o + 2] = a1; S[o + 3] = q1; S[o + 4] = a2; S[o + 5] = q2;
          S[o + 6] = a3; S[o + 7] = q3; S[o + 8] = a4; S[o + 9] = q4; S[o + 10] = a5; S[o + 11] = q5;
          cnt[slot] = k;
        }
        cur = w;
        slot++;
        win[slot] = w;
        first[slot] = i;
        k = 0;
        s0 = v0; s1 = v1; s2 = v2; s3 = v3; s4 = v4; s5 = v5;
        a0 = a1 = a2 = a3 = a4 = a5 = 0;
        q0 = q1 = q2 = q3 = q4 = q5 = 0;
      }
    }
    last[slot] = i;
    k++;
    const d0 = v0 - s0, d1 = v1 - s1, d2 = v2 - s2, d3 = v3 - s3, d4 = v4 - s4, d5 = v5 - s5;
    a0 += d0; q0 += d0 * d0;
    a1 += d1; q1 += d1 * d1;
    a2 += d2; q2 += d2 * d2;
    a3 += d3; q3 += d3 * d3;
    a4 += d4; q4 += d4 * d4;
    a5 += d5; q5 += d5 * d5;
  }
  if (slot >= 0) {
    const o = slot * 12;
    S[o] = a0; S[o + 1] = q0; S[o + 2] = a1; S[o + 3] = q1; S[o + 4] = a2; S[o + 5] = q2;
    S[o + 6] = a3; S[o + 7] = q3; S[o + 8] = a4; S[o + 9] = q4; S[o + 10] = a5; S[o + 11] = q5;
    cnt[slot] = k;
  }
  return slot + 1;
}
