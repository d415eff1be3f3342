import type { Step } from '../recording/recording.ts';
import { degToRad } from '../units.ts';
import { poseDcm, type EulerDeg, type PoseName, type PoseSpec } from './poses.ts';
import { Timeline } from './timeline.ts';

/**
 * Scenario plans: a timeline of poses and turns plus the labelled steps an experiment screen
 * would have created. Unlabelled transitions separate the steps. Step windows are inset by
 * SETTLE_S so that no labelled sample carries motion (sample-and-hold, jitter).
 */
export const SCENARIO_NAMES = ['static', 'six-position', 'leveling', 'drift', 'handled', 'custom'] as const;
export type ScenarioName = (typeof SCENARIO_NAMES)[number];

export const SIX_POSITION_POSES: readonly PoseName[] = ['x_up', 'x_down', 'y_up', 'y_down', 'z_up', 'z_down'];
export const TURN_LABELS = ['rot_x_ccw', 'rot_x_cw', 'rot_y_ccw', 'rot_y_cw', 'rot_z_ccw', 'rot_z_cw'] as const;
const SETTLE_S = 0.1;

/**
 * Leveling reference poses. The paper's Table 6 angles were not available, so this is a
 * documented set: level, single-axis tilts of ±10–20°, combined tilts up to 30°, various headings.
 */
export const LEVELING_POSES: readonly EulerDeg[] = [
  { rollDeg: 0, pitchDeg: 0, headingDeg: 0 },
  { rollDeg: 10, pitchDeg: 0, headingDeg: 45 },
  { rollDeg: 0, pitchDeg: 10, headingDeg: 90 },
  { rollDeg: -15, pitchDeg: 20, headingDeg: 180 },
  { rollDeg: 30, pitchDeg: -10, headingDeg: 270 },
  { rollDeg: -5, pitchDeg: -30, headingDeg: 315 },
];

/** Quasi-level pose of the drift test (a phone on a real table is never exactly level). */
export const DRIFT_POSE: EulerDeg = { rollDeg: 0.4, pitchDeg: -0.6, headingDeg: 30 };

export type CustomItem =
  | { pose: PoseSpec; holdS: number; transitionS?: number; label?: string }
  | { turnDeg: number; durationS: number; stillS?: number; label?: string }
  | { holdS: number; label?: string };

export interface ScenarioParams {
  /** static/drift: total duration, s. */
  durationS?: number;
  /** six-position / leveling: still time per pose, s (default 30). */
  holdS?: number;
  /** six-position: duration of each 360° turn, s (default 12). */
  turnS?: number;
  /** six-position: still time before and after each turn inside its step, s (default 3). */
  stillS?: number;
  /** Unlabelled transition between poses, s (default 4). */
  transitionS?: number;
  /** static / drift: the pose (default z_up; drift: DRIFT_POSE). */
  pose?: PoseSpec;
  /** leveling: the still poses, in order (default LEVELING_POSES); steps pos1 … posN. */
  poses?: readonly EulerDeg[];
  /** Heading for named poses, degrees (default 0: device y axis to north when level). */
  headingDeg?: number;
  /** handled: still time before and after the handling, s (default 10 and 20). */
  stillBeforeS?: number;
  stillAfterS?: number;
  /** custom: the sequence. */
  items?: CustomItem[];
}

export interface ScenarioPlan {
  name: ScenarioName;
  timeline: Timeline;
  steps: Step[];
  durationS: number;
  description: string;
}

export function isScenarioName(s: string): s is ScenarioName {
  return (SCENARIO_NAMES as readonly string[]).includes(s);
}

export function planScenario(name: ScenarioName, p: ScenarioParams = {}): ScenarioPlan {
  switch (name) {
    case 'static':
      return planStatic(p);
    case 'six-position':
      return planSixPosition(p);
    case 'leveling':
      return planLeveling(p);
    case 'drift':
      return planDrift(p);
    case 'handled':
      return planHandled(p);
    case 'custom':
      return planCustom(p);
  }
}

/** Collects steps while a timeline is being built. */
class Builder {
  readonly steps: Step[] = [];
  constructor(readonly tl: Timeline) {}
  labelled(label: string, body: () => void): void {
    const start = this.tl.endS;
    body();
    this.steps.push({ label, startS: start + SETTLE_S, endS: this.tl.endS - SETTLE_S });
  }
}

function planStatic(p: ScenarioParams): ScenarioPlan {
  const durationS = p.durationS ?? 60;
  const tl = new Timeline(poseDcm(p.pose ?? 'z_up', p.headingDeg ?? 0));
  tl.hold(durationS);
  return { name: 'static', timeline: tl, steps: [], durationS, description: `static, ${durationS} s, still` };
}

function planSixPosition(p: ScenarioParams): ScenarioPlan {
  const holdS = p.holdS ?? 30;
  const turnS = p.turnS ?? 12;
  const stillS = p.stillS ?? 3;
  const trS = p.transitionS ?? 4;
  const h = p.headingDeg ?? 0;
  const tl = new Timeline(poseDcm('x_up', h));
  const b = new Builder(tl);
  tl.hold(1);
  for (const pose of SIX_POSITION_POSES) {
    tl.moveTo(poseDcm(pose, h), trS);
    b.labelled(pose, () => tl.hold(holdS));
  }
  for (const axis of ['x', 'y', 'z'] as const) {
    tl.moveTo(poseDcm(`${axis}_up`, h), trS);
    for (const dir of ['ccw', 'cw'] as const) {
      tl.hold(1);
      b.labelled(`rot_${axis}_${dir}`, () => {
        tl.hold(stillS);
        tl.turnAboutUp((dir === 'ccw' ? 2 : -2) * Math.PI, turnS);
        tl.hold(stillS);
      });
    }
  }
  tl.hold(1);
  return {
    name: 'six-position',
    timeline: tl,
    steps: b.steps,
    durationS: tl.endS,
    description: `six-position calibration: 6 poses × ${holdS} s, 6 turns of 360° in ${turnS} s`,
  };
}

function planLeveling(p: ScenarioParams): ScenarioPlan {
  const holdS = p.holdS ?? 30;
  const trS = p.transitionS ?? 4;
  const poses = p.poses ?? LEVELING_POSES;
  if (poses.length === 0) throw new Error('leveling scenario needs at least one pose');
  const tl = new Timeline(poseDcm(poses[0]));
  const b = new Builder(tl);
  tl.hold(1);
  poses.forEach((pose, i) => {
    if (i > 0) tl.moveTo(poseDcm(pose), trS);
    b.labelled(`pos${i + 1}`, () => tl.hold(holdS));
  });
  tl.hold(1);
  return { name: 'leveling', timeline: tl, steps: b.steps, durationS: tl.endS, description: `leveling: ${poses.length} tilt poses × ${holdS} s` };
}

function planDrift(p: ScenarioParams): ScenarioPlan {
  const durationS = p.durationS ?? 120;
  const tl = new Timeline(poseDcm(p.pose ?? DRIFT_POSE, p.headingDeg ?? 0));
  const b = new Builder(tl);
  b.labelled('drift', () => tl.hold(durationS));
  return { name: 'drift', timeline: tl, steps: b.steps, durationS, description: `drift test: ${durationS} s quasi-level` };
}

/**
 * A phone lying still, picked up and handled, put back: still for `stillBeforeS` (default 10 s),
 * ~7 s of turns about the up axis and tilts about x with peak rates of 100–280 °/s (the smooth
 * profile peaks at 2·angle/duration), back to the same pose, still for `stillAfterS` (20 s).
 * No labelled steps (a plain recording). Truth for the stillness tests (docs/stillness.md):
 * the motion lies in [stillBeforeS, stillBeforeS + HANDLED_MOTION_S].
 */
export const HANDLED_MOTION_S = 7.2;

function planHandled(p: ScenarioParams): ScenarioPlan {
  const before = p.stillBeforeS ?? 10;
  const after = p.stillAfterS ?? 20;
  const c0 = poseDcm(p.pose ?? 'z_up', p.headingDeg ?? 0);
  const tl = new Timeline(c0);
  const deg = degToRad;
  tl.hold(before);
  tl.turnAboutUp(deg(90), 1); // peak 180 °/s
  tl.rotate([1, 0, 0], deg(40), 0.6); // 133 °/s
  tl.turnAboutUp(deg(-180), 1.3); // 277 °/s
  tl.hold(0.3);
  tl.rotate([1, 0, 0], deg(-40), 0.8); // 100 °/s
  tl.turnAboutUp(deg(150), 1.5); // 200 °/s
  tl.moveTo(c0, before + HANDLED_MOTION_S - tl.endS); // back to the start pose
  tl.hold(after);
  return {
    name: 'handled',
    timeline: tl,
    steps: [],
    durationS: tl.endS,
    description: `handled: still ${before} s, turned and tilted at 100–280 °/s for ${HANDLED_MOTION_S} s, still ${after} s`,
  };
}

function planCustom(p: ScenarioParams): ScenarioPlan {
  const items = p.items ?? [];
  if (items.length === 0) throw new Error('custom scenario needs items (poses and turns)');
  const first = items.find((it) => 'pose' in it) as { pose: PoseSpec } | undefined;
  const h = p.headingDeg ?? 0;
  const tl = new Timeline(poseDcm(first?.pose ?? 'z_up', h));
  const b = new Builder(tl);
  for (const it of items) {
    const body = customBody(tl, it, h, p.transitionS ?? 4);
    if (it.label) b.labelled(it.label, body);
    else body();
  }
  return { name: 'custom', timeline: tl, steps: b.steps, durationS: tl.endS, description: `custom: ${items.length} items` };
}

function customBody(tl: Timeline, it: CustomItem, h: number, trS: number): () => void {
  if ('pose' in it) {
    const c1 = poseDcm(it.pose, h);
    tl.moveTo(c1, it.transitionS ?? trS);
    return () => tl.hold(it.holdS);
  }
  if ('turnDeg' in it) {
    return () => {
      tl.hold(it.stillS ?? 0);
      tl.turnAboutUp(degToRad(it.turnDeg), it.durationS);
      tl.hold(it.stillS ?? 0);
    };
  }
  return () => tl.hold(it.holdS);
}
