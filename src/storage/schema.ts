import type { DBSchema } from 'idb';
import type { Gap, RecordingMeta, Step } from '../core/recording/recording.ts';
import type { CalibrationProfile } from '../core/calibration/profile.ts';

/** What a session is for; decides which screen opens it. */
export type ExperimentKind = 'free' | 'allan' | 'calibration' | 'leveling' | 'drift' | 'imported' | 'example';

/**
 * 'importing': an import being saved in several transactions (import-save.ts); never listed, and
 * deleted at the next start when its page died before the last transaction.
 */
export type SessionStatus = 'recording' | 'complete' | 'interrupted' | 'importing';

/** One session's metadata row. Samples live in `chunks`. */
export interface SessionRecord {
  id: string;
  name: string;
  kind: ExperimentKind;
  status: SessionStatus;
  createdEpochMs: number;
  updatedEpochMs: number;
  meta: RecordingMeta;
  steps: Step[];
  gaps: Gap[];
  /** Derived as chunks are appended (kept in the same transaction as the chunk). */
  sampleCount: number;
  firstTimeS: number;
  lastTimeS: number;
  chunkCount: number;
  bytes: number;
  sampleRateHz?: number;
  /** Detected quantization step per channel (null = full precision). */
  quantization?: Record<string, number | null>;
  linkedCalibrationId?: string;
}

/**
 * About one second of samples. Time is a Float64 base plus Float32 offsets (< 2 s, so the
 * offsets resolve 0.1 µs) — 4 + 6·4 = 28 bytes per sample (issue target: at most 32) — or
 * Float64 offsets (32 bytes) where Float32 would move the intervals of a fast stream
 * (chunks.ts `timeOffsets`; a 1 MHz import).
 * `values` is column-major: channel c (CHANNEL_NAMES order) at [c·n, (c+1)·n).
 */
export interface ChunkRecord {
  sessionId: string;
  seq: number;
  t0S: number;
  dtS: Float32Array | Float64Array;
  values: Float32Array;
}

/**
 * About one second of one sensor's own samples (`Recording.native`: imports whose sensors keep
 * their own clocks), laid out like ChunkRecord with three channels: 16 bytes per sample.
 */
export interface StreamChunkRecord {
  sessionId: string;
  sensor: 'acc' | 'gyro';
  seq: number;
  t0S: number;
  dtS: Float32Array | Float64Array;
  /** Column-major x, y, z. */
  values: Float32Array;
}

export interface StoredProfile {
  id: string;
  name: string;
  createdEpochMs: number;
  device?: string;
  sessionId?: string;
  profile: CalibrationProfile;
}

export interface LabDB extends DBSchema {
  sessions: { key: string; value: SessionRecord; indexes: { 'by-created': number } };
  chunks: { key: [string, number]; value: ChunkRecord };
  /** Since version 2. */
  streams: { key: [string, string, number]; value: StreamChunkRecord };
  profiles: { key: string; value: StoredProfile };
  settings: { key: string; value: unknown };
  /** Since version 3 (before, `settings` under `prediction:<lab>:<sessionId>`). */
  predictions: { key: [string, string]; value: StoredPrediction; indexes: { 'by-session': string } };
  /** Since version 4: each session's min/max pyramid (overview-store.ts), built when saved or first drawn. */
  overviews: { key: [string, number]; value: OverviewRecord };
}

/**
 * One level of a session's overview pyramid (overview-pyramid.ts), or at `level` −1 its head:
 * the level counts, the session totals it was built from (a session that grew since is built
 * again) and the chunks' first times (`chunkT0S`, so a deep zoom reads only its chunks).
 */
export interface OverviewRecord {
  sessionId: string;
  level: number;
  sampleCount: number;
  chunkCount: number;
  levelCounts: number[];
  chunkT0S?: Float64Array;
  blockSamples: number;
  tFirstS: Float64Array;
  tLastS: Float64Array;
  min: Float32Array;
  max: Float32Array;
  minFirst: Uint8Array;
}

/** A student's prediction for one lab and session (prediction-store.ts has the verbs). */
export interface StoredPrediction {
  lab: 'allan' | 'calibration' | 'leveling' | 'drift';
  sessionId: string;
  createdEpochMs: number;
  /** Named values, units in the names (e.g. `horizontalM`, `accZBiasMgal`). */
  values: Record<string, string | number>;
}

export const DB_NAME = 'inertial-lab';
/**
 * 1: sessions, chunks, profiles, settings. 2: + streams (each sensor on its own clock).
 * 3: + predictions (moved out of settings by the upgrade, db.ts).
 * 4: + overviews (empty; each session's pyramid is built when it is saved or first drawn).
 */
export const DB_VERSION = 4;
