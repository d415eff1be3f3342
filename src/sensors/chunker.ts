import type { MotionSample } from './motion-sample.ts';

/** At most this many samples are buffered (bounded memory: ~1 s even at 500 Hz). */
const MAX_SAMPLES = 1024;

/** A flushed batch, times in seconds of session time (since the session's first sample). */
export interface SampleBatch {
  timeS: Float64Array;
  channels: Float32Array[];
}

/**
 * Buffers samples in preallocated typed arrays and hands out ~1 s batches (docs/platform.md:
 * write ≈ 1 s chunks, one transaction each). Nothing accumulates beyond one batch.
 */
export class SampleChunker {
  private readonly t = new Float64Array(MAX_SAMPLES);
  private readonly ch = Array.from({ length: 6 }, () => new Float32Array(MAX_SAMPLES));
  private n = 0;
  private originMs: number | null = null;
  private lastTMs = -Infinity;
  duplicates = 0;

  /** `offsetS`: session time of the first sample (0, or later when a session is continued). */
  constructor(
    private readonly spanS = 1,
    readonly offsetS = 0,
  ) {}

  /** Session time (s) of a sample time on the page clock, once the origin is set. */
  sessionTimeS(tMs: number): number {
    return this.offsetS + (tMs - (this.originMs ?? tMs)) / 1000;
  }

  /** Session time origin (ms on the page clock), set by the first sample. */
  get origin(): number | null {
    return this.originMs;
  }

  /** Adds a sample; returns a batch when ~spanS is buffered (or the buffer is full). */
  push(s: MotionSample): SampleBatch | null {
    if (s.tMs <= this.lastTMs) {
      this.duplicates++; // non-increasing timestamp: never store it (time must increase)
      return null;
    }
    this.lastTMs = s.tMs;
    this.originMs ??= s.tMs;
    const i = this.n++;
    this.t[i] = this.sessionTimeS(s.tMs);
    this.ch[0][i] = s.acc[0];
    this.ch[1][i] = s.acc[1];
    this.ch[2][i] = s.acc[2];
    this.ch[3][i] = s.gyro[0];
    this.ch[4][i] = s.gyro[1];
    this.ch[5][i] = s.gyro[2];
    if (this.n === MAX_SAMPLES || this.t[i] - this.t[0] >= this.spanS) return this.flush();
    return null;
  }

  /** Hands out whatever is buffered (visibility change, stop). */
  flush(): SampleBatch | null {
    if (this.n === 0) return null;
    const batch = { timeS: this.t.slice(0, this.n), channels: this.ch.map((c) => c.slice(0, this.n)) };
    this.n = 0;
    return batch;
  }

  get buffered(): number {
    return this.n;
  }
}
