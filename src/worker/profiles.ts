import type { CalibrationProfile } from '../core/calibration/profile.ts';
import { PAPER_PROFILE_ID, paperProfile } from '../core/paper/paper-units.ts';
import { labDb } from '../storage/db.ts';
import { getProfile } from '../storage/profile-store.ts';
import { DataError } from '../core/errors.ts';
import { WORKER_TEXTS as T } from './texts.ts';

/** Built-in profiles by id: the paper's Tables 4 and 5 (not stored: the same constants everywhere). */
const BUILTIN: Record<string, () => CalibrationProfile> = { [PAPER_PROFILE_ID]: paperProfile };

/**
 * The calibration profile for an analysis: a built-in one by its id, else the stored one ("raw"
 * when no id is given).
 */
export async function profileById(id: string | undefined): Promise<CalibrationProfile | undefined> {
  if (!id) return undefined;
  if (id in BUILTIN) return BUILTIN[id]();
  const p = await getProfile(await labDb(), id);
  if (!p) throw new DataError({ text: T('profileGone') });
  return p.profile;
}
