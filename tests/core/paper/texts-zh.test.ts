import { describe, expect, it } from 'vitest';
import { PAPER_COURSE, PAPER_DRIFT } from '../../../src/core/paper/niu2015.ts';
import { PAPER_TEXTS } from '../../../src/core/paper/texts.ts';
import { sayText } from '../../../src/ui/i18n/core-text.ts';
import { ENGLISH_RUN, inChinese } from '../../ui/i18n/zh-helpers.ts';

describe("the paper's sentences (CoreText) in both languages", () => {
  it('every key the data names exists, and says Chinese without English sentences left', () => {
    const keys = [
      ...PAPER_DRIFT.reasons,
      ...PAPER_COURSE.steps,
      ...PAPER_COURSE.courses.flatMap((c) => [`courseObjectives_${c.id}`, `courseFirst_${c.id}`, `courseSecond_${c.id}`] as const),
    ];
    expect(keys).toHaveLength(3 + 4 + 12);
    for (const k of Object.keys(PAPER_TEXTS.en) as (keyof typeof PAPER_TEXTS.en)[]) {
      const ct = PAPER_TEXTS(k);
      expect(ct.code).toBe(`paper.${k}`);
      const zh = inChinese(() => sayText(ct));
      expect(zh, k).toMatch(/[\u4e00-\u9fff]/);
      expect(zh.replace(/Inertial Lab|Educ\. Sci\.|iPhone|Allan|WGS-84/g, ''), k).not.toMatch(ENGLISH_RUN);
    }
    for (const k of keys) expect(PAPER_TEXTS.en, k).toHaveProperty(k);
  });

  it('the units reading gives the numbers it rests on', () => {
    const t = PAPER_TEXTS('unitsReading').text;
    expect(t).toMatch(/°\/h\/√Hz/);
    expect(t).toMatch(/94\.2–123\.1 °\/h\/√Hz = 0\.026–0\.034 °\/s\/√Hz/);
  });
});
