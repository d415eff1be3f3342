import type { CoreText } from '../text.ts';
import { PAPER_COURSE_TEXTS } from './paper/texts.ts';
import { PAPER_CONDITIONS, PAPER_COURSE } from '../paper/niu2015.ts';
import type { Course } from './course-setup.ts';

/**
 * The course as Niu et al. 2015 ran it (Table 7 and Section 5): four courses of one day (6 class
 * hours, two halves of 3), the Allan data recorded the night before (8 h), and the four steps of
 * every course. The lecturer mode's default course follows it; the words are CoreTexts
 * (./paper/texts.ts; Chinese in ui/i18n/messages/core-course-paper.ts).
 */
export { PAPER_COURSE_TEXTS };

const T = PAPER_COURSE_TEXTS;
type Key = Parameters<typeof T>[0];

export interface PaperCourseDay {
  id: (typeof PAPER_COURSE.courses)[number]['id'];
  title: CoreText;
  objectives: CoreText;
  firstHalf: CoreText;
  secondHalf: CoreText;
  /** Done before the day (the Allan course: the 8-hour record the night before). */
  before?: CoreText;
  classHours: number;
}

/** Table 7: the four days, in order. */
export const PAPER_COURSE_DAYS: readonly PaperCourseDay[] = PAPER_COURSE.courses.map((c) => ({
  id: c.id,
  title: T(`${c.id}Title` as Key),
  objectives: T(`${c.id}Objectives` as Key),
  firstHalf: T(`${c.id}First` as Key),
  secondHalf: T(`${c.id}Second` as Key),
  ...(c.id === 'allan' && PAPER_COURSE.allanRecordedNightBefore ? { before: T('allanBefore') } : {}),
  classHours: PAPER_COURSE.classHoursPerCourse,
}));

/** Section 5: the four steps of every course. */
export const PAPER_COURSE_STEPS: readonly CoreText[] = [T('step1'), T('step2'), T('step3'), T('step4')];

/** The paper's durations as a course's: 8 h Allan record, 7 min per pose, 4 min per tilt, 2 min drift. */
export const PAPER_COURSE_DURATIONS: Course['durations'] = {
  allanMinS: PAPER_CONDITIONS.allanDurationS,
  calibrationStaticS: PAPER_CONDITIONS.poseDurationS,
  levelingAverageS: PAPER_CONDITIONS.levelingDurationS,
  driftS: PAPER_CONDITIONS.driftDurationS,
};

/** The plan as the default course's notes for the students, in the language `say` speaks. */
export function paperCourseNotes(say: (t: CoreText) => string): string {
  const days = PAPER_COURSE_DAYS.map((d, i) =>
    say(T('notesDay', { n: i + 1, title: d.title, objectives: d.objectives, first: d.firstHalf, second: d.secondHalf })) + (d.before ? ` ${say(d.before)}` : ''));
  const [s1, s2, s3, s4] = PAPER_COURSE_STEPS;
  return [say(T('notesIntro')), ...days, say(T('notesSteps', { s1, s2, s3, s4 }))].join('\n');
}
