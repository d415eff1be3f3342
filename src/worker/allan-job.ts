import { analyzeAllan, type AllanOptions } from '../core/allan/analyze.ts';
import { describeProblem, isDataError, plainProblem, type DataProblem } from '../core/errors.ts';
import type { Recording } from '../core/recording/recording.ts';

/**
 * A one-shot worker for one Allan analysis, started by api-allan.ts. analyzeAllan is synchronous
 * (≈ 1 s for 2 h of 60 Hz, far longer for the dense/all grids of a night), so a cancel message
 * sent to the main worker could not be read until it had finished; running it here lets the
 * main worker stay responsive and cancel by terminating this one.
 */
export type AllanJobMessage =
  | { type: 'progress'; fraction: number }
  | { type: 'done'; result: ReturnType<typeof analyzeAllan>; /** The analysis in this job, s (its own clock). */ computeS: number }
  | { type: 'error'; message: string; problem?: DataProblem };

const post = (m: AllanJobMessage) => (self as unknown as { postMessage(m: AllanJobMessage): void }).postMessage(m);

self.onmessage = (e: MessageEvent<{ rec: Recording; options: AllanOptions }>) => {
  try {
    const t0 = performance.now();
    let last = -1;
    const result = analyzeAllan(e.data.rec, e.data.options, (fraction) => {
      // ~100 messages at most: one per τ point of six axes is plenty for a progress bar.
      if (fraction - last >= 0.01) {
        last = fraction;
        post({ type: 'progress', fraction });
      }
    });
    post({ type: 'done', result, computeS: (performance.now() - t0) / 1000 });
  } catch (err) {
    if (isDataError(err)) post({ type: 'error', message: describeProblem(err), problem: plainProblem(err) });
    else post({ type: 'error', message: err instanceof Error ? err.message : String(err) });
  }
};
