import type { Recording } from '../recording/recording.ts';
import { deliveredEventCount } from './browser-timing.ts';
import { allocBuffers, SampleStream, type SampleBuffers } from './sample-stream.ts';
import { planScenario, type ScenarioName } from './scenarios.ts';
import { buildTruth, recordingHead, sessionSetup, type SimTruth, type SimulateOptions } from './simulate.ts';

/**
 * The same session as `simulateScenario`, sample for sample, but delivered in small pieces so
 * that a long one (the paper's 8 h at 100 Hz: 2.88 M samples, ≈ 160 MB as one Float64 recording)
 * never has to be held whole: the worker stores each piece as it comes (storage chunks of ~1 s).
 * Everything but the samples (steps, gaps, metadata, truth) is known before the first piece.
 */
export interface ChunkedSimulation {
  /** The recording without samples (timeS and the columns are empty). */
  head: Omit<Recording, 'timeS' | 'accMps2' | 'gyroDps'>;
  truth: SimTruth;
  /** Upper bound of the samples the session will have (late events without catch-up deliver fewer). */
  maxSamples: number;
  durationS: number;
  /**
   * The next piece of at most `samples` samples (the buffers are reused: copy what you keep
   * before the next call), or null when the session is complete.
   */
  next(samples: number): { buffers: SampleBuffers; n: number } | null;
}

export function simulateScenarioChunked(name: ScenarioName, options: SimulateOptions = {}, maxPiece = 6000): ChunkedSimulation {
  // the same setup as simulateScenario: preset rate, this session's switch-on bias, site, timing
  const setup = sessionSetup(options);
  const { preset, model, switchOn, seed, site, timing } = setup;
  const plan = planScenario(name, options);
  const max = deliveredEventCount(timing, plan.durationS);
  const stream = new SampleStream(plan.timeline, site, model, timing, seed);
  const buffers = allocBuffers(maxPiece);
  let n = 0;
  let ended = false;
  const truth = buildTruth(plan, preset, model, site, timing, seed, switchOn);
  return {
    head: recordingHead(name, plan, setup),
    truth,
    maxSamples: max,
    durationS: plan.durationS,
    next(samples: number) {
      if (ended || n >= max) return null;
      const want = Math.min(samples, maxPiece, max - n);
      const written = stream.fill(buffers, 0, want, plan.durationS);
      n += written;
      if (written < want) ended = true; // the clock reached the end of the session
      return written > 0 ? { buffers, n: written } : null;
    },
  };
}
