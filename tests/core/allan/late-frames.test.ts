import { describe, expect, it } from 'vitest';
import { analyzeAllan, type AllanResult } from '../../../src/core/allan/analyze.ts';
import { deliveredEventCount } from '../../../src/core/sim/browser-timing.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { syntheticRecording } from './synthetic-imu.ts';

/**
 * Largest |σ_b/σ_a − 1| over the axes at the τ each record resolves well: m from `fromM` up to
 * samples/800, i.e. at least 400 independent cluster pairs (σ_A known to ≈ 3.5 %, and a change
 * of a few slots moves it by ≲ 0.3 % by chance; where a handful of cluster differences decide
 * σ_A, any change to the data moves it by chance, −7 % at m = 32768 of 200 000 samples).
 */
function worstRatio(a: AllanResult, b: AllanResult, fromM = 1): number {
  let worst = 0;
  const maxM = a.span.samples / 800;
  for (const ax of Object.keys(a.axes) as (keyof AllanResult['axes'])[]) {
    const A = a.axes[ax];
    A.adev.forEach((v, i) => {
      if (A.m[i] < fromM || A.m[i] > maxM) return;
      worst = Math.max(worst, Math.abs(b.axes[ax].adev[i] / v - 1));
    });
  }
  return worst;
}

describe('Allan deviation of a browser recording with late frames', () => {
  const o = { preset: 'current-phone', durationS: 1800, seed: 9 } as const;
  const perfect = analyzeAllan(simulateScenario('static', o).recording);

  it('coalesced late events (2 % up to 3 frames): the whole record, each τ within the stated bound', () => {
    const late = simulateScenario('static', { ...o, jitterStdS: 0.0005, timestampResolutionS: 1e-4, late: { probability: 0.02, maxDelayS: 0.05 } }).recording;
    const r = analyzeAllan(late);
    expect(r.span.timing).toBe('on-grid');
    expect(r.span.reason.code).toBe('allan.spanNoGaps');
    expect(r.span.duration_s).toBeGreaterThan(0.999 * 1800);
    const ticks = deliveredEventCount({ eventRateHz: 60 }, 1800);
    expect(r.span.samples).toBe(ticks); // every slot of the clock, the missed ones bridged
    expect(r.span.missed_frames).toBe(ticks - late.timeS.length);
    const note = r.notes.find((n) => n.code === 'allan.timingOnGrid')!;
    const bound = Number(note.params.bound) / 100;
    expect(bound).toBeGreaterThan(0.02); // 2 % of events late, each missing ~1 slot
    expect(bound).toBeLessThan(0.05);
    // at the τ the record resolves, the late frames move σ_A by less than the bound the note states
    expect(worstRatio(perfect, r)).toBeLessThan(bound);
    // and the white noise agrees within 1 % on every axis (bias ≈ 0.75·p at mid τ, less in the fit)
    for (const ax of Object.keys(r.axes) as (keyof AllanResult['axes'])[]) {
      expect(Math.abs(r.axes[ax].coefficients.white_noise!.value / perfect.axes[ax].coefficients.white_noise!.value - 1)).toBeLessThan(0.01);
    }
  });

  it('catch-up events: no slot missed, the late samples counted in the bound', () => {
    const late = simulateScenario('static', { ...o, jitterStdS: 0.0005, timestampResolutionS: 1e-4, late: { probability: 0.02, maxDelayS: 0.05, catchUp: true } }).recording;
    const r = analyzeAllan(late);
    expect(r.span.missed_frames).toBe(0);
    const note = r.notes.find((n) => n.code === 'allan.timingOnGrid')!;
    expect(Number(note.params.late)).toBeGreaterThan(500);
    expect(worstRatio(perfect, r)).toBeLessThan(Number(note.params.bound) / 100);
  });

  it('isolated dropped frames (0.5 %): white-noise σ_A within 1 % at every τ ≥ 2 τ0 it resolves', () => {
    const w = { whiteN: 0.01 };
    const rec = syntheticRecording(200_000, 100, [w, w, w, w, w, w], 12);
    const keep = (i: number) => i % 200 !== 100;
    const idx = Array.from({ length: rec.timeS.length }, (_, i) => i).filter(keep);
    const pick = (c: ArrayLike<number>) => Float64Array.from(idx, (i) => c[i]);
    const dropped: Recording = { ...rec, timeS: pick(rec.timeS), accMps2: rec.accMps2.map(pick) as Recording['accMps2'], gyroDps: rec.gyroDps.map(pick) as Recording['gyroDps'] };
    const a = analyzeAllan(rec);
    const b = analyzeAllan(dropped);
    expect(b.span.missed_frames).toBe(1000);
    expect(b.span.samples).toBe(200_000);
    // 0.75·p = 0.4 % expected (docs/timing.md), 1 % the bound
    expect(worstRatio(a, b, 2)).toBeLessThan(0.01);
    expect(worstRatio(a, b, 2)).toBeGreaterThan(0.002); // the bridge does change the curve
  });
});
