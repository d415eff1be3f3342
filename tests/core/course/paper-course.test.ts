import { describe, expect, it } from 'vitest';
import { validateCourse, type Course } from '../../../src/core/course/course-setup.ts';
import { PAPER_COURSE_DAYS, PAPER_COURSE_DURATIONS, PAPER_COURSE_STEPS, paperCourseNotes } from '../../../src/core/course/paper-course.ts';
import { PAPER_COURSE } from '../../../src/core/paper/niu2015.ts';
import { DEFAULT_SETTINGS } from '../../../src/storage/settings-store.ts';
import { sayText } from '../../../src/ui/i18n/core-text.ts';
import { courseFromSettings } from '../../../src/ui/screens/lecturer/course-overrides.ts';
import { ENGLISH_RUN, inChinese } from '../../ui/i18n/zh-helpers.ts';

describe('the course as the paper ran it (Table 7, Section 5)', () => {
  it('four courses of one day, 2 × 3 class hours, in the paper’s order; the Allan data recorded the night before', () => {
    expect(PAPER_COURSE_DAYS.map((d) => d.id)).toEqual(['allan', 'calibration', 'leveling', 'drift']);
    expect(PAPER_COURSE_DAYS.every((d) => d.classHours === 6)).toBe(true);
    expect(PAPER_COURSE_DAYS.filter((d) => d.before).map((d) => d.id)).toEqual(['allan']);
    expect(PAPER_COURSE_DAYS[0].before!.text).toMatch(/8-hour static data is recorded the night before/);
    expect(PAPER_COURSE_STEPS).toHaveLength(PAPER_COURSE.steps.length);
    expect(PAPER_COURSE_STEPS[3].text).toMatch(/predict the results before processing/);
  });

  it('the default course: the paper’s durations (8 h, 7 min, 4 min, 2 min) and its plan as the notes, valid', () => {
    expect(PAPER_COURSE_DURATIONS).toEqual({ allanMinS: 28800, calibrationStaticS: 420, levelingAverageS: 240, driftS: 120 });
    const notes = paperCourseNotes(sayText);
    const c = courseFromSettings(structuredClone(DEFAULT_SETTINGS), 'Lab', notes);
    expect(validateCourse(c) as Course).toEqual(c);
    expect(c.notes).toBe(notes);
    expect(notes.split('\n')).toHaveLength(6);
    expect(notes).toMatch(/^The course as Niu et al\. 2015 ran it/);
    expect(notes).toMatch(/Day 1: Allan variance test\..*night before/);
    expect(notes).toMatch(/4\. The students predict the results before processing/);
    expect(notes.length).toBeLessThan(4000);
  });

  it('in Chinese too', () => {
    const zh = inChinese(() => paperCourseNotes(sayText));
    expect(zh).toMatch(/^参照 Niu 等 2015 年论文的课程安排/);
    expect(zh).toContain('第 1 天：阿伦方差测试');
    expect(zh.replace(/Niu|GNSS\/INS|IMU/g, '')).not.toMatch(ENGLISH_RUN);
    for (const d of PAPER_COURSE_DAYS) for (const t of [d.title, d.objectives, d.firstHalf, d.secondHalf]) expect(inChinese(() => sayText(t))).toMatch(/[\u4e00-\u9fff]/);
  });
});
