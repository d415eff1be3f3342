import { describe, expect, it } from 'vitest';
import { FrameClock, gapThresholdS } from '../../../src/core/recording/frame-clock.ts';
import { analyzeTiming, detectTimestampGaps } from '../../../src/core/recording/timing.ts';
import { summarizeRecording } from '../../../src/core/recording/summary.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { deliveredEventCount } from '../../../src/core/sim/browser-timing.ts';

const T = 1 / 60;
/** Stamps at slots k·T (+ a delay per slot); slots not listed are missing. */
const stamps = (slots: number[], delay: Record<number, number> = {}) => Float64Array.from(slots, (k) => k * T + (delay[k] ?? 0));
function slotsOf(t: Float64Array): number[] {
  const slots = new Float64Array(t.length);
  analyzeTiming(t, 0, t.length, slots);
  return Array.from(slots);
}

describe('frame clock: hand-worked cases at 60 Hz', () => {
  it('a dropped frame is one missed slot, not a gap', () => {
    const t = stamps([0, 1, 2, 4, 5, 6]);
    const s = analyzeTiming(t);
    expect(s.counts).toMatchObject({ missedFrames: 1, bridgedHoles: 1, longestHoleFrames: 1, doubledFrames: 0, gaps: 0 });
    expect(slotsOf(t)).toEqual([0, 1, 2, 4, 5, 6]);
    expect(detectTimestampGaps(t)).toEqual([]);
  });

  it('an event 0.7 frame late lands in the next slot, and goes back when the next one arrives on time', () => {
    const t = stamps([0, 1, 2, 3, 4, 5, 6], { 3: 0.7 * T });
    expect(slotsOf(t)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    const c = analyzeTiming(t).counts;
    expect(c).toMatchObject({ missedFrames: 0, bridgedHoles: 0, doubledFrames: 0, lateSamples: 1 });
  });

  it('a catch-up burst after an event 2.7 frames late resolves into its own slots', () => {
    // tick 3 fires 2.7 T late; ticks 4 and 5 (skipped meanwhile) fire 0.1 ms after it; 6 on time
    const t = Float64Array.from([0, T, 2 * T, 5.7 * T, 5.7 * T + 1e-4, 5.7 * T + 2e-4, 6 * T, 7 * T]);
    expect(slotsOf(t)).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
    expect(analyzeTiming(t).counts).toMatchObject({ missedFrames: 0, doubledFrames: 0, lateSamples: 3 }); // 3 slots reclaimed
  });

  it('two events in one tick with no hole before them are a doubled frame', () => {
    const t = Float64Array.from([0, T, 2 * T, 2 * T + 1e-4, 3 * T, 4 * T]);
    expect(slotsOf(t)).toEqual([0, 1, 2, 2, 3, 4]);
    expect(analyzeTiming(t).counts).toMatchObject({ missedFrames: 0, doubledFrames: 1 });
  });

  it('a 0.2 s hole is bridged (11 missed frames), a 0.3 s hole is a gap', () => {
    const bridged = stamps([0, 1, 2, 14, 15, 16]); // 12 T = 0.2 s
    expect(analyzeTiming(bridged).counts).toMatchObject({ missedFrames: 11, bridgedHoles: 1, longestHoleFrames: 11, gaps: 0 });
    const gapped = stamps([0, 1, 2, 20, 21, 22]); // 18 T = 0.3 s
    expect(analyzeTiming(gapped).counts).toMatchObject({ missedFrames: 0, gaps: 1 });
    expect(detectTimestampGaps(gapped)).toEqual([{ startS: 2 * T, endS: 20 * T, reason: 'timestamp' }]);
  });

  it('the gap threshold is max(0.25 s, 3 periods)', () => {
    expect(gapThresholdS(1 / 60)).toBe(0.25);
    expect(gapThresholdS(1)).toBe(3);
    expect(() => new FrameClock(0)).toThrow(/period/);
  });

  it('a clock whose period differs from the first guess stays locked (period refined from the slots)', () => {
    // 59.94 Hz stamps with every 50th frame dropped: the median guess is off by 0.1 %
    const slots = Array.from({ length: 20_000 }, (_, k) => k).filter((k) => k % 50 !== 25);
    const t = Float64Array.from(slots, (k) => k / 59.94);
    const s = analyzeTiming(t);
    expect(s.sampleRateHz).toBeCloseTo(59.94, 6);
    expect(s.counts.missedFrames).toBe(400);
    expect(s.counts.doubledFrames).toBe(0);
  });
});

describe('frame clock on the simulated browser (known truth)', () => {
  const base = { preset: 'current-phone', durationS: 600, seed: 4, jitterStdS: 0.0005, timestampResolutionS: 1e-4 } as const;

  it('coalesced late events: missed frames = timer ticks − delivered events, no gap', () => {
    const { recording } = simulateScenario('static', { ...base, late: { probability: 0.02, maxDelayS: 3 * T } });
    const ticks = deliveredEventCount({ eventRateHz: 60 }, 600);
    const s = summarizeRecording(recording);
    expect(ticks - recording.timeS.length).toBeGreaterThan(500); // the scenario really drops frames
    expect(s.late_frames.missed).toBe(ticks - recording.timeS.length);
    expect(s.late_frames.doubled).toBe(0);
    expect(s.gaps).toEqual([]);
    expect(s.sample_rate_hz).toBeCloseTo(60, 3); // the first and last stamps carry their delay: ≤ 3 frames over 600 s
    expect(s.late_frames.fraction_of_time).toBeCloseTo((ticks - recording.timeS.length) / ticks, 4);
  });

  it('catch-up late events: every event finds its own tick (no missed, no doubled)', () => {
    const { recording } = simulateScenario('static', { ...base, late: { probability: 0.02, maxDelayS: 3 * T, catchUp: true } });
    const s = summarizeRecording(recording);
    expect(recording.timeS.length).toBe(deliveredEventCount({ eventRateHz: 60 }, 600));
    expect(s.late_frames.missed).toBe(0);
    expect(s.late_frames.doubled).toBe(0);
    expect(s.gaps).toEqual([]);
  });

  it('a hidden page stays a gap among late frames', () => {
    const { recording } = simulateScenario('static', { ...base, late: { probability: 0.02, maxDelayS: 3 * T }, gaps: [{ startS: 200, endS: 230 }] });
    const s = summarizeRecording(recording);
    expect(s.gaps).toHaveLength(1);
    expect(s.gaps[0].reason).toBe('hidden');
  });
});

describe('live timing (the record screen) agrees with the saved analysis', () => {
  it('same gaps and the same late-frame count as analyzeTiming on the whole record', async () => {
    const { LiveTiming } = await import('../../../src/core/recording/timing.ts');
    const { recording } = simulateScenario('static', {
      preset: 'current-phone', durationS: 300, seed: 5, jitterStdS: 0.0005, timestampResolutionS: 1e-4,
      late: { probability: 0.02, maxDelayS: 3 * T }, gaps: [{ startS: 0.2, endS: 0.6 }, { startS: 100, endS: 101 }],
    });
    const live = new LiveTiming();
    const gaps = Array.from(recording.timeS).flatMap((t) => live.push(t));
    expect(gaps).toEqual(detectTimestampGaps(recording.timeS)); // the one in the warm-up too
    expect(gaps).toHaveLength(2);
    expect(live.missedFrames).toBe(analyzeTiming(recording.timeS).counts.missedFrames);
    expect(live.missedFrames).toBeGreaterThan(200);
  });
});
