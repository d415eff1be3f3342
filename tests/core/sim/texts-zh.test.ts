import { describe, expect, it } from 'vitest';
import { exampleSessions, exampleTitle } from '../../../src/core/sim/examples.ts';
import { getPreset, presetText, PRESETS } from '../../../src/core/sim/presets.ts';
import { sayText } from '../../../src/ui/i18n/core-text.ts';
import { ENGLISH_RUN, inChinese } from '../../ui/i18n/zh-helpers.ts';

describe('presets and examples in Chinese', () => {
  it('every built-in preset has its title, provenance and units note as catalogue texts, English unchanged', () => {
    for (const p of PRESETS) {
      for (const field of ['title', 'provenance', 'unitsNote'] as const) {
        const ct = presetText(p, field);
        expect(ct, `${p.name} ${field}`).not.toBeNull();
        expect(ct!.text).toBe(p[field]);
        const zh = inChinese(() => sayText(ct!));
        expect(zh).toMatch(/[\u4e00-\u9fff]/);
        // ids, units and the journal citation aside, no English sentence is left
        expect(zh.replace(/iPhone|Educ\. Sci\.|docs\/platform\.md|Allan|Chrome|MEMS|IMU/g, ''), `${p.name} ${field}`).not.toMatch(ENGLISH_RUN);
      }
    }
    const chrome = inChinese(() => sayText(presetText(getPreset('current-phone-chrome')!, 'provenance')!));
    expect(chrome).toMatch(/^有依据的合理数值.*取整步长与 Chrome 的处理一致/);
  });

  it('an edited provenance or an unknown preset has no catalogue text (its own words are shown)', () => {
    const p = getPreset('ideal')!;
    p.provenance = 'my own numbers';
    expect(presetText(p, 'provenance')).toBeNull();
    expect(presetText(p, 'title')?.code).toBe('sim.idealTitle');
    expect(presetText({ ...p, name: 'mine' }, 'title')).toBeNull();
  });

  it('example titles: English names the stored session, the progress phrase is said in Chinese', () => {
    const ex = exampleSessions().find((e) => e.id === 'example-drift')!;
    expect(ex.title.text).toBe('Drift test: 120 s still');
    expect(exampleTitle(ex.title.text)?.code).toBe('sim.exDriftTitle');
    expect(exampleTitle('reading')).toBeUndefined();
    expect(inChinese(() => sayText(ex.title))).toBe('漂移测试：静止 120 s');
    expect(inChinese(() => sayText(ex.description))).not.toMatch(ENGLISH_RUN);
  });
});
