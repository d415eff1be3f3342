import { sessionsApi } from './api-sessions.ts';
import { calibrationApi } from './api-calibration.ts';
import { levelingApi } from './api-leveling.ts';
import { allanApi } from './api-allan.ts';
import { driftApi } from './api-drift.ts';
import { stillnessApi } from './api-stillness.ts';

export type { ProgressFn, WorkerFailure, WorkerResult } from './result.ts';
export type { ImportOutcome, PreparedImport } from './api-sessions.ts';

/**
 * The worker's one typed API (Comlink, `typeof api`). Long calls take a jobId for `cancel` and
 * a progress callback; results are plain objects; nothing here touches the DOM. Each area adds
 * its verbs in its own `api-<area>.ts` and one spread line here.
 */
export const api = {
  ...sessionsApi,
  ...calibrationApi,
  ...levelingApi,
  ...allanApi,
  ...driftApi,
  ...stillnessApi,
};

export type WorkerApi = typeof api;
