import { describe, expect, it } from 'vitest';
import { DEFAULT_SETTINGS, type LabSettings } from '../../../src/storage/settings-store.ts';
import { DEFAULT_TARGET_S, recordTarget, targetProgress } from '../../../src/ui/recording/record-target.ts';
import { courseFromSettings } from '../../../src/ui/screens/lecturer/course-overrides.ts';

const settings = (patch: Partial<LabSettings> = {}): LabSettings => ({ ...structuredClone(DEFAULT_SETTINGS), ...patch });

describe('recording targets (the lecturer’s durations)', () => {
  it('without a course: the app’s own lengths; drift stops by itself, Allan is a minimum', () => {
    expect(recordTarget('allan', settings())).toEqual({ kind: 'allan', seconds: DEFAULT_TARGET_S.allan, autoStop: false, course: null });
    expect(recordTarget('drift', settings())).toEqual({ kind: 'drift', seconds: DEFAULT_TARGET_S.drift, autoStop: true, course: null });
    expect(recordTarget('free', settings())).toBeNull();
    expect(recordTarget('leveling', settings())).toBeNull();
  });

  it('the lecturer form starts from the paper\'s course (Table 7: 8 h Allan record, 2 min drift); without a course the app asks 2 h', () => {
    const c = courseFromSettings(settings(), 'Week 1');
    expect(c.durations.allanMinS).toBe(8 * 3600);
    expect(c.durations.driftS).toBe(120);
    expect(DEFAULT_TARGET_S.allan).toBe(2 * 3600);
    expect(recordTarget('allan', settings())?.seconds).toBe(2 * 3600);
  });

  it('an applied course sets both lengths and is named', () => {
    const course = courseFromSettings(settings(), 'Week 3');
    course.durations.allanMinS = 3 * 3600;
    course.durations.driftS = 45;
    const s = settings({ course });
    expect(recordTarget('allan', s)).toEqual({ kind: 'allan', seconds: 10800, autoStop: false, course: 'Week 3' });
    expect(recordTarget('drift', s)).toEqual({ kind: 'drift', seconds: 45, autoStop: true, course: 'Week 3' });
  });

  it('progress is clamped to [0, 1]', () => {
    const g = recordTarget('drift', settings())!;
    expect(targetProgress(g, -1)).toBe(0);
    expect(targetProgress(g, 60)).toBeCloseTo(0.5, 12);
    expect(targetProgress(g, 500)).toBe(1);
  });
});
