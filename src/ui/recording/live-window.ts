import { detectQuantization } from '../../core/recording/quantization.ts';
import { analyzeTiming } from '../../core/recording/timing.ts';
import type { MotionSample } from '../../sensors/motion-sample.ts';

/** The last few seconds of samples, for the live plot and live statistics (fixed memory). */
export class LiveWindow {
  readonly t: Float64Array;
  readonly ch: Float32Array[];
  private head = 0;
  private count = 0;

  constructor(readonly capacity = 1200) {
    this.t = new Float64Array(capacity);
    this.ch = Array.from({ length: 6 }, () => new Float32Array(capacity));
  }

  push(tS: number, s: MotionSample): void {
    const i = this.head;
    this.t[i] = tS;
    for (let c = 0; c < 3; c++) {
      this.ch[c][i] = s.acc[c];
      this.ch[c + 3][i] = s.gyro[c];
    }
    this.head = (i + 1) % this.capacity;
    this.count = Math.min(this.count + 1, this.capacity);
  }

  get size(): number {
    return this.count;
  }

  /** Chronological copies of time and channels (for plotting and statistics). */
  ordered(): { t: Float64Array; ch: Float32Array[] } {
    const n = this.count;
    const start = (this.head - n + this.capacity) % this.capacity;
    const take = <T extends Float64Array | Float32Array>(a: T, out: T): T => {
      for (let k = 0; k < n; k++) out[k] = a[(start + k) % this.capacity];
      return out;
    };
    return { t: take(this.t, new Float64Array(n)), ch: this.ch.map((c) => take(c, new Float32Array(n))) };
  }

  /** Rate and jitter of the window's timestamps (the timing model, docs/timing.md); quantization step per channel. */
  stats(): { rateHz: number; jitterMs: number; quantization: (number | null)[]; distinct: number[] } {
    const { t, ch } = this.ordered();
    const timing = analyzeTiming(t);
    const q = ch.map((c) => detectQuantization(c));
    return {
      rateHz: timing.sampleRateHz,
      jitterMs: timing.jitterS * 1000,
      quantization: q.map((r) => r.step),
      distinct: q.map((r) => r.distinctValues),
    };
  }
}
