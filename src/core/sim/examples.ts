import type { CoreText } from '../text.ts';
import { PAPER_CONDITIONS, PAPER_TABLE6 } from '../paper/niu2015.ts';
import { SIM_TEXTS as T } from './texts.ts';
import type { EulerDeg } from './poses.ts';
import { planScenario, type ScenarioName } from './scenarios.ts';
import { browserTimingOptions, simulateScenario, type SimulateOptions, type SimulationResult } from './simulate.ts';
import { simulateScenarioChunked, type ChunkedSimulation } from './simulate-chunks.ts';

/**
 * Built-in example sessions, generated on the device from a seed (nothing is shipped). Each
 * descriptor is cheap; `generate()` / `chunked()` do the work, in the worker.
 *
 * Two groups:
 * - `short`: quick examples stamped as a phone browser does (60 Hz, late frames), added together
 *   from the home screen on first start;
 * - `paper`: the four experiments as Niu et al. 2015 ran them (the ones a lecturer shows): the
 *   `iphone4-paper` preset at the Wuhan lab's latitude, 100 Hz on the sensor's own clock as the
 *   paper's logging app wrote it (no browser late frames), the paper's durations and poses. Each
 *   is generated when it is first opened (`onDemand`): the 8-hour one has 2.88 M samples.
 */
export type ExampleGroup = 'short' | 'paper';

export interface ExampleSession {
  /** Stable id (storage key suffix). */
  id: string;
  group: ExampleGroup;
  /** Generated only when the user opens it (not with the first-start batch). */
  onDemand: boolean;
  /** Shown while generating; its English `.text` names the stored session (stored data stays as saved). */
  title: CoreText;
  description: CoreText;
  scenario: ScenarioName;
  options: SimulateOptions;
  durationS: number;
  /** Samples the session will have (for progress bars and storage estimates). */
  approxSamples: number;
  generate(): SimulationResult;
  /** The same session in pieces (simulate-chunks.ts), for storing without holding it whole. */
  chunked(): ChunkedSimulation;
}

/** Height of the Wuhan lab above the ellipsoid (not in the paper; a round figure for the city). */
export const PAPER_LAB_HEIGHT_M = 30;

/** The paper's leveling poses: Table 6's reference angles (turntable roll, platform pitch), heading 0. */
export const PAPER_LEVELING_POSES: readonly EulerDeg[] = PAPER_TABLE6.map((r) => ({ rollDeg: r.rollReferenceDeg, pitchDeg: r.pitchReferenceDeg, headingDeg: 0 }));

/** The paper's drift test: z up on a level platform, y axis to north. */
export const PAPER_DRIFT_POSE: EulerDeg = { rollDeg: 0, pitchDeg: 0, headingDeg: 0 };

/** One full turn about each axis by hand: its duration and the still time around it, s. */
export const PAPER_TURN_S = 12;
export const PAPER_TURN_STILL_S = 3;

type Def = Omit<ExampleSession, 'generate' | 'chunked' | 'approxSamples' | 'durationS'>;

function shortExamples(seed: number): Def[] {
  // stamped as a phone browser does (docs/timing.md): dispatch jitter and 2 % late events
  const base = { preset: 'iphone4-paper', rateHz: 60, latDeg: 30.5, heightM: 30, ...browserTimingOptions(60) };
  const short = { group: 'short', onDemand: false } as const;
  return [
    { ...short, id: 'example-allan-2h', title: T('exAllanTitle'), description: T('exAllanDescription'), scenario: 'static', options: { ...base, seed, durationS: 7200 } },
    { ...short, id: 'example-calibration', title: T('exCalibrationTitle'), description: T('exCalibrationDescription'), scenario: 'six-position', options: { ...base, seed: seed + 1 } },
    { ...short, id: 'example-leveling', title: T('exLevelingTitle'), description: T('exLevelingDescription'), scenario: 'leveling', options: { ...base, seed: seed + 2 } },
    { ...short, id: 'example-drift', title: T('exDriftTitle'), description: T('exDriftDescription'), scenario: 'drift', options: { ...base, seed: seed + 3, durationS: 120 } },
  ];
}

function paperExamples(seed: number): Def[] {
  const c = PAPER_CONDITIONS;
  // the paper's logging app at 100 Hz: timestamps of the sensor's own clock (no jitter, no late events)
  const base = { preset: 'iphone4-paper', rateHz: c.rateHz, latDeg: c.latDeg, heightM: PAPER_LAB_HEIGHT_M };
  const paper = { group: 'paper', onDemand: true } as const;
  return [
    { ...paper, id: 'paper-allan-8h', title: T('exPaperAllanTitle'), description: T('exPaperAllanDescription'), scenario: 'static',
      options: { ...base, seed: seed + 10, durationS: c.allanDurationS, pose: 'z_up' } },
    { ...paper, id: 'paper-calibration', title: T('exPaperCalibrationTitle'), description: T('exPaperCalibrationDescription'), scenario: 'six-position',
      options: { ...base, seed: seed + 11, holdS: c.poseDurationS, turnS: PAPER_TURN_S, stillS: PAPER_TURN_STILL_S } },
    { ...paper, id: 'paper-leveling', title: T('exPaperLevelingTitle'), description: T('exPaperLevelingDescription'), scenario: 'leveling',
      options: { ...base, seed: seed + 12, holdS: c.levelingDurationS, poses: PAPER_LEVELING_POSES } },
    { ...paper, id: 'paper-drift', title: T('exPaperDriftTitle'), description: T('exPaperDriftDescription'), scenario: 'drift',
      options: { ...base, seed: seed + 13, durationS: c.driftDurationS, pose: PAPER_DRIFT_POSE } },
  ];
}

export function exampleSessions(seed = 2015): ExampleSession[] {
  return [...shortExamples(seed), ...paperExamples(seed)].map((d) => {
    const durationS = planScenario(d.scenario, d.options).durationS;
    return {
      ...d,
      durationS,
      approxSamples: Math.round(durationS * (d.options.rateHz ?? 60)),
      generate: () => simulateScenario(d.scenario, d.options),
      chunked: () => simulateScenarioChunked(d.scenario, d.options),
    };
  });
}

const EXAMPLE_TITLES: readonly CoreText[] = exampleSessions().map((e) => e.title);

/** The catalogue title of the example whose English title is `english` (a worker's progress phrase), if any. */
export function exampleTitle(english: string): CoreText | undefined {
  return EXAMPLE_TITLES.find((t) => t.text === english);
}
