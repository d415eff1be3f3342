import { defineCoreTexts } from '../text.ts';

/** What the initial leveling says to the user (src/core/text.ts; Chinese in ui/i18n/messages/core-leveling.ts). */
export const LEVELING_TEXTS = defineCoreTexts('leveling', {
  noSamples: 'the recording has no samples',
  stepNoSamples: 'step {step} has no samples',
  noStepInSpan: 'no labelled step lies between {from} s and {to} s',
});
