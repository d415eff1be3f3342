import type { AllanAxis, AllanResult } from './analyze.ts';

/**
 * What the app's main worker needs of an Allan analysis without running one (issue 18: the
 * analysis itself, ~25 kB, is loaded only by the nested job worker or, where there is none, on
 * demand): the axis names, the join of split analyses and the cancel error.
 */
export const AXIS_NAMES = ['acc_x', 'acc_y', 'acc_z', 'gyro_x', 'gyro_y', 'gyro_z'] as const;
export type AxisName = (typeof AXIS_NAMES)[number];

/** Thrown (name 'AllanCancelled') when `isCancelled()` turns true mid-analysis. */
export class AllanCancelled extends Error {
  constructor() {
    super('Allan analysis cancelled');
    this.name = 'AllanCancelled';
  }
}

/**
 * Joins analyses of disjoint axis subsets of the same recording and options (axes in order). The
 * record-level parts (span, timing, notes) are the first part's: later parts may be run with
 * `recordNotes: false`.
 */
export function mergeAllanResults(parts: AllanResult[]): AllanResult {
  if (parts.length === 0) throw new Error('mergeAllanResults: nothing to merge');
  const axes = {} as Record<AxisName, AllanAxis>;
  for (const name of AXIS_NAMES) {
    const from = parts.find((p) => p.axes[name]);
    if (from) axes[name] = from.axes[name];
  }
  const clocks = Object.assign({}, ...parts.map((p) => p.clocks ?? {})) as AllanResult['clocks'];
  return { ...parts[0], axes, ...(parts[0].clocks ? { clocks } : {}) };
}
