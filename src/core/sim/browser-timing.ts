import type { Rng } from '../random/seeded.ts';

/**
 * What a phone browser delivers (docs/platform.md): DeviceMotion events on a fixed timer
 * (Chrome 16.7 ms, iOS 1/60 s) that repeat the last sensor value when the sensor has produced
 * nothing new (sample-and-hold); the sensor itself may run at another rate. Timestamps are
 * dispatch times with jitter and a 0.1 ms granularity (Chrome). Hidden-page spans deliver
 * nothing (gaps). Quantization is part of the sensor model (rounding commutes with holding).
 */
export interface BrowserTiming {
  /** Event (timer) rate, Hz; 60 in Chrome and Safari. */
  eventRateHz: number;
  /** Rate of the underlying sensor, Hz; default = eventRateHz (one fresh value per event). */
  sensorRateHz?: number;
  /** Standard deviation of the timestamp jitter, s (seeded; clipped to ±0.4 event periods). */
  jitterStdS?: number;
  /** Timestamp granularity, s (Chrome: 1e-4); 0 = exact. */
  timestampResolutionS?: number;
  /** Spans with no events (e.g. page hidden), s, in nominal time. */
  gaps?: { startS: number; endS: number }[];
  /** Events the busy main thread delays (docs/timing.md); none by default. */
  late?: LateEvents;
}

/**
 * A late event (Blink's repeating timer, docs/timing.md): with `probability` per event, its
 * dispatch is delayed by D, uniform in (0, maxDelayS]; it carries the sensor value at its
 * dispatch time; the timer ticks that fell within the delay are skipped (coalesced), or, with
 * `catchUp`, fired right after it (two or more events in one tick, carrying the same value).
 */
export interface LateEvents {
  probability: number;
  maxDelayS: number;
  catchUp?: boolean;
}

/** What a phone browser's main thread does to a long recording: 2 % of events up to 3 frames late. */
export function realisticLateEvents(rateHz = 60): LateEvents {
  return { probability: 0.02, maxDelayS: 3 / rateHz };
}

export function defaultTiming(rateHz = 60): BrowserTiming {
  return { eventRateHz: rateHz };
}

export function checkTiming(t: BrowserTiming): void {
  if (!(t.eventRateHz > 0) || !Number.isFinite(t.eventRateHz)) throw new Error(`eventRateHz must be > 0, got ${t.eventRateHz}`);
  if (t.sensorRateHz !== undefined && !(t.sensorRateHz > 0)) throw new Error(`sensorRateHz must be > 0, got ${t.sensorRateHz}`);
  for (const g of t.gaps ?? []) if (!(g.endS > g.startS)) throw new Error(`gap end must follow its start: ${g.startS}–${g.endS}`);
  const l = t.late;
  if (l && (!(l.probability >= 0 && l.probability <= 1) || !(l.maxDelayS > 0))) {
    throw new Error(`late events need a probability in [0, 1] and maxDelayS > 0, got ${l.probability}, ${l.maxDelayS}`);
  }
}

/**
 * The event clock: `advance()` moves to the next delivered event and sets its nominal time,
 * timestamp and the index/time of the sensor sample it carries. Allocation-free.
 */
export class EventClock {
  /** Index of the next event on the timer grid (events in gaps are counted, not delivered). */
  private e = 0;
  nominalS = 0;
  timestampS = -Infinity;
  sensorIndex = -1;
  sensorTimeS = 0;
  private readonly eventDt: number;
  private readonly sensorHz: number;
  private readonly jitterSd: number;
  private readonly maxJitter: number;
  private readonly res: number;
  private readonly gaps: { startS: number; endS: number }[];
  private gapIdx = 0;
  private catchUpLeft = 0;

  constructor(
    readonly timing: BrowserTiming,
    private readonly rng: Rng,
    startEvent = 0,
  ) {
    checkTiming(timing);
    this.eventDt = 1 / timing.eventRateHz;
    this.sensorHz = timing.sensorRateHz ?? timing.eventRateHz;
    this.jitterSd = timing.jitterStdS ?? 0;
    this.maxJitter = 0.4 * this.eventDt;
    this.res = timing.timestampResolutionS ?? 0;
    this.gaps = [...(timing.gaps ?? [])].sort((a, b) => a.startS - b.startS);
    this.e = startEvent;
  }

  /** Nominal time of the next event that `advance` will consider (gaps not yet skipped). */
  peekNominalS(): number {
    return this.e * this.eventDt;
  }

  advance(): void {
    if (this.catchUpLeft > 0) {
      // a tick skipped by a late event, fired right after it with the same sensor value
      this.catchUpLeft--;
      this.nominalS = this.e++ * this.eventDt;
      this.timestampS += this.res > 0 ? this.res : 1e-4;
      return;
    }
    let t = this.e * this.eventDt;
    while (this.inGap(t)) t = ++this.e * this.eventDt;
    this.e++;
    this.nominalS = t;
    const late = this.timing.late;
    const delay = late && late.probability > 0 && this.rng.uniform() < late.probability ? late.maxDelayS * (1 - this.rng.uniform()) : 0;
    const dispatch = t + delay;
    if (delay > 0) {
      // the ticks that fell within the delay: coalesced, or queued right behind this event
      let missed = 0;
      while ((this.e + missed) * this.eventDt <= dispatch && !this.inGap((this.e + missed) * this.eventDt)) missed++;
      if (late!.catchUp) this.catchUpLeft = missed;
      else this.e += missed;
    }
    // Latest sensor sample at or before the event fires (1e-9: float guard on exact ticks).
    this.sensorIndex = Math.floor(dispatch * this.sensorHz + 1e-9);
    this.sensorTimeS = this.sensorIndex / this.sensorHz;
    let ts = dispatch;
    if (this.jitterSd > 0) {
      const j = this.jitterSd * this.rng.normal();
      ts += Math.max(-this.maxJitter, Math.min(this.maxJitter, j));
    }
    if (this.res > 0) ts = Math.round(ts / this.res) * this.res;
    if (!(ts > this.timestampS)) ts = this.timestampS + (this.res > 0 ? this.res : 1e-9);
    this.timestampS = ts;
  }

  private inGap(t: number): boolean {
    const g = this.gaps;
    while (this.gapIdx < g.length && t >= g[this.gapIdx].endS) this.gapIdx++;
    return this.gapIdx < g.length && t >= g[this.gapIdx].startS;
  }
}

/** Number of events delivered with nominal time in [0, durationS) (exact, gaps excluded). */
export function deliveredEventCount(timing: BrowserTiming, durationS: number): number {
  const dt = 1 / timing.eventRateHz;
  const total = Math.max(0, Math.ceil(durationS / dt - 1e-9));
  let n = total;
  for (const g of timing.gaps ?? []) {
    const a = Math.max(0, Math.ceil(g.startS / dt - 1e-9));
    const b = Math.min(total, Math.ceil(g.endS / dt - 1e-9));
    if (b > a) n -= b - a;
  }
  return n;
}
