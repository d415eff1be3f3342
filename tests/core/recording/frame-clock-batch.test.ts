import { describe, expect, it } from 'vitest';
import { FrameClock } from '../../../src/core/recording/frame-clock.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

/**
 * FrameClock.pushAll (the analyses' batch loop, issue 18) against push one stamp at a time (what
 * the recorder does live, and what runClock did): the same slots, moves of late samples, counts
 * (the residual sums bit for bit), spanned time and slots, and clock state.
 */
function oneByOne(t: Float64Array, periodS: number) {
  const clock = new FrameClock(periodS);
  const slots = new Float64Array(t.length);
  let spannedS = 0;
  let spannedSlots = 0;
  let prev = 0;
  for (let i = 0; i < t.length; i++) {
    const s = clock.push(t[i]);
    slots[i] = s;
    for (const run of clock.shifts) for (let j = 1; j <= run; j++) slots[i - j] -= 1;
    if (i > 0 && !clock.lastWasGap) {
      spannedS += t[i] - t[i - 1];
      spannedSlots += s - prev;
    }
    prev = s;
  }
  clock.closeHole();
  return { slots, spannedS, spannedSlots, counts: { ...clock.counts }, slot: clock.slot, lastWasGap: clock.lastWasGap };
}

function batch(t: Float64Array, periodS: number) {
  const clock = new FrameClock(periodS);
  const slots = new Float64Array(t.length);
  const { spannedS, spannedSlots } = clock.pushAll(t, 0, t.length, slots);
  clock.closeHole();
  return { slots, spannedS, spannedSlots, counts: { ...clock.counts }, slot: clock.slot, lastWasGap: clock.lastWasGap };
}

const T = 1 / 60;
const base = { preset: 'current-phone', durationS: 600, seed: 5, jitterStdS: 0.0005, timestampResolutionS: 1e-4 } as const;

describe('FrameClock.pushAll = push one by one', () => {
  const cases: [string, Float64Array][] = [
    ['coalesced late events', simulateScenario('static', { ...base, late: { probability: 0.02, maxDelayS: 3 * T } }).recording.timeS],
    ['late events with catch-up bursts (doubled frames)', simulateScenario('static', { ...base, late: { probability: 0.03, maxDelayS: 3 * T, catchUp: true } }).recording.timeS],
    ['late events and a 30 s hidden page', simulateScenario('static', { ...base, late: { probability: 0.02, maxDelayS: 3 * T }, gaps: [{ startS: 200, endS: 230 }] }).recording.timeS],
  ];
  // stamps on no clock at all (the resampled case) and a drifting clock: every branch of push
  const rng = createRng(4);
  cases.push(['random stamps', Float64Array.from({ length: 5000 }, (_, i) => i * T + 2 * T * rng.uniform()).sort()]);
  // every 97th event delivered twice, 0.1 ms apart, with no hole before it: doubled frames
  const once = cases[0][1];
  cases.push(['doubled frames', Float64Array.from({ length: once.length + Math.floor(once.length / 97) }, (_, k) => once[k - Math.floor(k / 98)] + (k % 98 === 97 ? 1e-4 : 0))]);
  cases.push(['a clock 0.3 % slower than the period', Float64Array.from({ length: 20000 }, (_, i) => i * T * 1.003 + 0.001 * rng.normal())]);
  for (const [name, t] of cases) {
    it(name, () => {
      const ref = oneByOne(t, T);
      const got = batch(t, T);
      expect(got).toEqual(ref); // Object.is per element and count: bit-identical
      // the case reaches the branches it is named for (else the comparison proves little)
      const c = ref.counts;
      if (name.startsWith('coalesced') || name.includes('hidden')) expect(c.missedFrames).toBeGreaterThan(100); // ~700 in 600 s
      if (name.includes('late')) expect(c.lateSamples).toBeGreaterThan(100); // 340–1500 moved back
      if (name.includes('hidden')) expect(c.gaps).toBe(1);
      if (name.startsWith('doubled')) expect(c.doubledFrames).toBeGreaterThan(100); // ~370 inserted
      if (name.startsWith('random')) expect(Math.min(c.missedFrames, c.doubledFrames)).toBeGreaterThan(0);
    });
  }

  it('a clock that already holds stamps goes on where push left it', () => {
    const t = cases[1][1];
    const ref = oneByOne(t, T);
    const clock = new FrameClock(T);
    const slots = new Float64Array(t.length);
    for (let i = 0; i < 100; i++) slots[i] = clock.push(t[i]); // no moves this early (checked by the comparison)
    clock.pushAll(t, 100, t.length, slots.subarray(100));
    clock.closeHole();
    expect({ ...clock.counts }).toEqual(ref.counts);
    expect(slots).toEqual(ref.slots);
  });
});
