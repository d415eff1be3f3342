import { proxy } from 'comlink';
import { parseProfile, serializeProfile } from '../../core/calibration/profile-io.ts';
import type { CalibrationProfile } from '../../core/calibration/profile.ts';
import { degToRad } from '../../core/units.ts';
import type { SessionRecord } from '../../storage/schema.ts';
import { getSettingsRecord } from '../../storage/settings-store.ts';
import type { WorkerResult } from '../../worker/api.ts';
import type { DriftProfileChoice } from '../../worker/api-drift.ts';
import type { AppContext } from '../context.ts';
import { localGravity } from '../gravity.ts';
import { truthRecordKey } from '../screens/calibration/wizard-runner.ts';
import type { LabResult, ReportLab } from './report-model.ts';
import { chosenProfile } from '../components/profile-picker.ts';

/** The profile choice of a report: '' = raw, TRUTH = the simulator's truth, else a profile-store id. */
export const TRUTH = '__truth__';

export interface LabRun {
  result: LabResult;
  /** The calibration profile JSON for the ZIP: the estimate (calibration) or the one used (others). */
  profileJson: { name: string; text: string } | null;
  /** The simulator's truth profile (calibration tables show it beside the estimates). */
  truth: CalibrationProfile | null;
}

/** Labs whose results can be compensated with a chosen profile. */
export const USES_PROFILE: Record<ReportLab, boolean> = { allan: true, calibration: false, leveling: true, drift: true };

/** The default choice: the simulated truth for example sessions of drift and leveling (as their screens do), else raw. */
export function defaultProfileChoice(lab: ReportLab, s: SessionRecord): string {
  return (lab === 'drift' || lab === 'leveling') && s.meta.extra?.truth ? TRUTH : '';
}

function parseTruth(text: string | undefined): CalibrationProfile | null {
  if (!text) return null;
  try {
    return parseProfile(text, 'simulated truth profile');
  } catch {
    return null;
  }
}

/** The lab's own site for the drift INS: where an example was simulated, else Settings. */
function driftSite(ctx: AppContext, s: SessionRecord): { latDeg: number; heightM: number } {
  const lat = Number(s.meta.extra?.lat_deg);
  const h = Number(s.meta.extra?.height_m);
  return s.meta.extra?.lat_deg !== undefined && Number.isFinite(lat) && Number.isFinite(h) ? { latDeg: lat, heightM: h } : { latDeg: ctx.settings.latDeg, heightM: ctx.settings.heightM };
}

/**
 * Re-runs the lab's analysis of a session through the existing worker verbs, with the screens'
 * default options (octave τ grid; leveling over 10 s with heading 0; the settings' gravity).
 */
export async function runLab(ctx: AppContext, lab: ReportLab, s: SessionRecord, choice: string, jobId: number, onProgress: (f: number) => void): Promise<WorkerResult<LabRun>> {
  const progress = proxy((f: number) => onProgress(f));
  const truth = parseTruth(s.meta.extra?.truth ?? (lab === 'calibration' ? await getSettingsRecord<string>(ctx.db, truthRecordKey(s.id)) : undefined));
  const stored = choice && choice !== TRUTH ? await chosenProfile(ctx, choice) : undefined;
  const used: CalibrationProfile | null = choice === TRUTH ? truth : (stored?.profile ?? null);
  const usedJson = used ? { name: 'profile-used.json', text: serializeProfile(used) } : null;
  const ok = (result: LabResult, profileJson = usedJson): WorkerResult<LabRun> => ({ ok: true, value: { result, profileJson, truth } });
  switch (lab) {
    case 'allan': {
      const r = await ctx.worker.allanSession(s.id, { profileId: stored?.id }, jobId, progress);
      return r.ok ? ok({ lab, value: r.value }, stored ? usedJson : null) : r;
    }
    case 'drift': {
      const profile: DriftProfileChoice = choice === TRUTH ? { kind: 'truth' } : stored ? { kind: 'stored', id: stored.id } : { kind: 'none' };
      const long = s.lastTimeS - s.firstTimeS > 600; // the drift screen holds the height of long runs by default
      const r = await ctx.worker.driftSession(s.id, { ...driftSite(ctx, s), profile, holdHeight: long }, jobId, progress);
      return r.ok ? ok({ lab, value: r.value }) : r;
    }
    case 'leveling': {
      onProgress(0.5);
      const g = typeof truth?.gravity === 'number' && s.meta.extra?.truth ? truth.gravity : localGravity(ctx.settings).gravityMps2;
      const r = await ctx.worker.levelSession(s.id, { gravityMps2: g, profileId: stored?.id, truthProfile: choice === TRUTH });
      onProgress(1);
      return r.ok ? ok({ lab, value: r.value }) : r;
    }
    case 'calibration': {
      const g = localGravity(ctx.settings).gravityMps2;
      const r = await ctx.worker.calibrateSession(s.id, { gravityMps2: g, latitudeRad: degToRad(ctx.settings.latDeg) }, jobId, progress);
      return r.ok ? ok({ lab, value: r.value }, { name: 'profile.json', text: serializeProfile({ ...r.value, name: r.value.name ?? s.name }) }) : r;
    }
  }
}
