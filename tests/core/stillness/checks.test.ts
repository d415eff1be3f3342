import { describe, expect, it } from 'vitest';
import { analyzeAllan } from '../../../src/core/allan/analyze.ts';
import { calibrateFromRecording } from '../../../src/core/calibration/estimate.ts';
import { runDrift } from '../../../src/core/ins/drift.ts';
import { levelSteps } from '../../../src/core/leveling/level-steps.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';

const handled = simulateScenario('handled', { preset: 'iphone4-paper', seed: 3, stillAfterS: 40 }).recording;
const codes = (notes: { code: string }[]) => notes.map((n) => n.code);

describe('the experiments say where the phone moved', () => {
  it('allan: a note over a span with motion, none over the still part', () => {
    const moved = analyzeAllan(handled, { axes: ['gyro_z'] });
    const note = moved.notes.find((n) => n.code === 'stillness.allanMoved');
    expect(note?.text).toMatch(/^the phone moved between 10\.\d s and 1[67]\.\d s \(up to 2\d\d °\/s\): the Allan variance test needs a static record/);
    expect(codes(analyzeAllan(handled, { axes: ['gyro_z'], fromS: 18 }).notes)).not.toContain('stillness.allanMoved');
  });

  it('drift: the first note says it moved, and "the truth is zero motion" is not said', () => {
    const r = runDrift(handled, { latDeg: 30, heightM: 0 });
    expect(r.moving).toHaveLength(1);
    expect(r.notes[0].code).toBe('stillness.driftMoved');
    expect(codes(r.notes)).not.toContain('ins.noteTruthZero');
    const still = runDrift(handled, { latDeg: 30, heightM: 0, fromS: 18 });
    expect(still.moving).toEqual([]);
    expect(codes(still.notes)).toContain('ins.noteTruthZero');
    expect(still.start_time_s).toBeGreaterThanOrEqual(18);
  });

  it('leveling: each step says whether it moved', () => {
    const [all] = levelSteps(handled, { gravityMps2: 9.79 });
    expect(all.moving).toHaveLength(1);
    const [after] = levelSteps(handled, { gravityMps2: 9.79, fromS: 18 });
    expect(after.moving).toEqual([]);
  });

  it('calibration: a static pose with a knock in it is warned about; the turns are meant to move', () => {
    const { recording } = simulateScenario('six-position', { preset: 'current-phone', seed: 4, holdS: 10, turnS: 6, stillS: 2 });
    const clean = calibrateFromRecording(recording, { gravityMps2: 9.79 });
    expect(codes(clean.warnings)).not.toContain('stillness.poseMoved');
    const z = recording.steps.find((s) => s.label === 'z_up')!;
    const mid = (z.startS + z.endS) / 2;
    recording.timeS.forEach((t, i) => {
      if (t >= mid && t < mid + 0.1) recording.accMps2[0][i] += 3;
    });
    const knocked = calibrateFromRecording(recording, { gravityMps2: 9.79 });
    const w = knocked.warnings.filter((n) => n.code === 'stillness.poseMoved');
    expect(w).toHaveLength(1);
    expect(w[0].text).toMatch(/^pose z_up: the phone moved between \d+\.\d s and \d+\.\d s \(up to \d+(\.\d)? °\/s\); its mean includes that motion: redo the pose$/);
  });
});
