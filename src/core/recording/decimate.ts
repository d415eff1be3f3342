import type { Column } from './recording.ts';

/**
 * Min/max envelope for plotting (docs/platform.md: downsample to a few times the plot width):
 * each of `buckets` equal time bins contributes its minimum and maximum, in time order, so
 * spikes survive decimation. Returns at most 2·buckets points per channel.
 */
export interface Envelope {
  timeS: Float64Array;
  values: Float64Array[];
}

export function minMaxEnvelope(timeS: Float64Array, channels: Column[], buckets: number, fromS?: number, toS?: number): Envelope {
  const n = timeS.length;
  const t0 = fromS ?? (n ? timeS[0] : 0);
  const t1 = toS ?? (n ? timeS[n - 1] : 0);
  if (n === 0 || buckets < 1) return { timeS: new Float64Array(0), values: channels.map(() => new Float64Array(0)) };
  let start = 0;
  while (start < n && timeS[start] < t0) start++;
  let end = start;
  while (end < n && timeS[end] <= t1) end++;
  if (end - start <= 2 * buckets) {
    return {
      timeS: timeS.slice(start, end),
      values: channels.map((c) => Float64Array.from(c.subarray(start, end))),
    };
  }
  const width = (t1 - t0) / buckets || 1;
  const outT: number[] = [];
  const outV: number[][] = channels.map(() => []);
  let i = start;
  for (let b = 0; b < buckets && i < end; b++) {
    const edge = t0 + (b + 1) * width;
    const first = i;
    while (i < end && (timeS[i] < edge || b === buckets - 1)) i++;
    if (i === first) continue;
    // one min and one max per channel; the envelope's time stamps are the bin's first and last
    outT.push(timeS[first], timeS[i - 1]);
    channels.forEach((c, k) => {
      let lo = Infinity;
      let hi = -Infinity;
      let loAt = first;
      let hiAt = first;
      for (let j = first; j < i; j++) {
        const v = c[j];
        if (v < lo) {
          lo = v;
          loAt = j;
        }
        if (v > hi) {
          hi = v;
          hiAt = j;
        }
      }
      if (loAt <= hiAt) outV[k].push(lo, hi);
      else outV[k].push(hi, lo);
    });
  }
  return { timeS: Float64Array.from(outT), values: outV.map((v) => Float64Array.from(v)) };
}
