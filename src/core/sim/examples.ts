import type { CoreText } from '../text.ts';
import { SIM_TEXTS as T } from './texts.ts';
import { planScenario, type ScenarioName } from './scenarios.ts';
import { browserTimingOptions, simulateScenario, type SimulateOptions, type SimulationResult } from './simulate.ts';

/**
 * Built-in example sessions, generated on the device from a seed (nothing is shipped). Each
 * descriptor is cheap; `generate()` does the work (the 2-hour static one takes a few seconds —
 * call it in the worker, lazily, when the user opens it or on first start).
 */
export interface ExampleSession {
  /** Stable id (storage key suffix). */
  id: string;
  /** Shown while generating; its English `.text` names the stored session (stored data stays as saved). */
  title: CoreText;
  description: CoreText;
  scenario: ScenarioName;
  options: SimulateOptions;
  /** Samples the session will have (for progress bars and storage estimates). */
  approxSamples: number;
  generate(): SimulationResult;
}

const EXAMPLE_TITLES: readonly CoreText[] = [T('exAllanTitle'), T('exCalibrationTitle'), T('exLevelingTitle'), T('exDriftTitle')];

export function exampleSessions(seed = 2015): ExampleSession[] {
  // stamped as a phone browser does (docs/timing.md): dispatch jitter and 2 % late events
  const base = { preset: 'iphone4-paper', rateHz: 60, latDeg: 30.5, heightM: 30, ...browserTimingOptions(60) };
  const defs: Omit<ExampleSession, 'generate' | 'approxSamples'>[] = [
    {
      id: 'example-allan-2h',
      title: T('exAllanTitle'),
      description: T('exAllanDescription'),
      scenario: 'static',
      options: { ...base, seed, durationS: 7200 },
    },
    {
      id: 'example-calibration',
      title: T('exCalibrationTitle'),
      description: T('exCalibrationDescription'),
      scenario: 'six-position',
      options: { ...base, seed: seed + 1 },
    },
    {
      id: 'example-leveling',
      title: T('exLevelingTitle'),
      description: T('exLevelingDescription'),
      scenario: 'leveling',
      options: { ...base, seed: seed + 2 },
    },
    {
      id: 'example-drift',
      title: T('exDriftTitle'),
      description: T('exDriftDescription'),
      scenario: 'drift',
      options: { ...base, seed: seed + 3, durationS: 120 },
    },
  ];
  return defs.map((d) => ({
    ...d,
    approxSamples: Math.round(planScenario(d.scenario, d.options).durationS * (d.options.rateHz ?? 60)),
    generate: () => simulateScenario(d.scenario, d.options),
  }));
}

/** The catalogue title of the example whose English title is `english` (a worker's progress phrase), if any. */
export function exampleTitle(english: string): CoreText | undefined {
  return EXAMPLE_TITLES.find((t) => t.text === english);
}
