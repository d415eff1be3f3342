import { defineCoreTexts } from '../text.ts';

/** What the stillness check says to the user (src/core/text.ts; Chinese in ui/i18n/messages/core-stillness.ts). */
export const STILLNESS_TEXTS = defineCoreTexts('stillness', {
  // {where} is one `span` or a list of them (`spans`); each says its peak rate.
  span: 'between {start} s and {end} s (up to {peak} °/s)',
  spans: '{first}, {rest}',
  movedOnce: 'the phone moved {where}',
  movedMany: 'the phone moved {n} times: {where}',
  movedMore: '{shown} and {more} more time(s)',
  // what each experiment does about it
  levelRefused: '{moved}: leveling needs the phone still; pick a still span with --from/--to ({longest})',
  levelStepMoved: 'step {step}: {moved}; its angles would average over the motion: redo the position or pick a still span with --from/--to ({longest})',
  levelStepMovedShort: 'step {step}: {moved}; its angles average over the motion',
  driftRefused: '{moved}: the drift test needs the phone still (its truth is zero motion); pick a still span with --from/--to ({longest})',
  driftMoved:
    '{moved}. The drift test assumes zero motion: the positions, speeds and angles shown include that motion and are not sensor drift; pick a still span.',
  allanMoved: '{moved}: the Allan variance test needs a static record; the curve over those spans shows the motion, not the sensor noise. Pick a still span.',
  poseMoved: 'pose {pose}: {moved}; its mean includes that motion: redo the pose',
  longestStill: 'the longest still span is {start} s to {end} s',
  noStill: 'no still span of at least {min} s was found',
});
