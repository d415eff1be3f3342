import { STILLNESS_TEXTS } from '../../../core/stillness/texts.ts';
import { defineMessages } from '../i18n.ts';

/** What the stillness check says to the user, in Chinese (src/core/stillness/texts.ts). */
export const tCoreStillness = defineMessages(STILLNESS_TEXTS.en, {
  span: '在 {start} s 到 {end} s 之间（最高 {peak} °/s）',
  spans: '{first}，{rest}',
  movedOnce: '手机{where}移动过',
  movedMany: '手机移动过 {n} 次：{where}',
  movedMore: '{shown}，另有 {more} 次',
  levelRefused: '{moved}：调平需要手机静止；请用 --from/--to 选择一段静止区间（{longest}）',
  levelStepMoved: '步骤 {step}：{moved}；其角度会把运动平均进去：请重做该位置，或用 --from/--to 选择一段静止区间（{longest}）',
  levelStepMovedShort: '步骤 {step}：{moved}；其角度把运动平均进去了',
  driftRefused: '{moved}：漂移试验需要手机静止（其真值为零运动）；请用 --from/--to 选择一段静止区间（{longest}）',
  driftMoved: '{moved}。漂移试验假定零运动：下面的位置、速度和角度包含了这段运动，并不是传感器漂移；请选择一段静止区间。',
  allanMoved: '{moved}：阿伦方差试验需要静态记录；这些区间上的曲线反映的是运动，而不是传感器噪声。请选择一段静止区间。',
  poseMoved: '姿态 {pose}：{moved}；其均值包含了这段运动：请重做该姿态',
  longestStill: '最长的静止区间为 {start} s 到 {end} s',
  noStill: '没有找到至少 {min} s 的静止区间',
});
