import { LEVELING_TEXTS } from '../../../core/leveling/texts.ts';
import { defineMessages } from '../i18n.ts';

/** What the initial leveling says to the user, in Chinese (src/core/leveling/texts.ts). */
export const tCoreLeveling = defineMessages(LEVELING_TEXTS.en, {
  noSamples: '该记录没有样本',
  stepNoSamples: '步骤 {step} 没有样本',
  noStepInSpan: '{from} s 到 {to} s 之间没有带标签的步骤',
});
