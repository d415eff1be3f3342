import type { CalibrationProfile } from '../../core/calibration/profile.ts';
import { PAPER_PROFILE_ID, paperProfile } from '../../core/paper/paper-units.ts';
import type { AppContext } from '../context.ts';
import { h } from '../dom.ts';
import { formatDate } from '../i18n/i18n.ts';
import { tComponents as t } from '../i18n/messages/components.ts';
import { getProfile, listProfiles } from '../../storage/profile-store.ts';

/**
 * "Raw", every saved calibration profile, and the built-in one: the paper's Tables 4 and 5 (for
 * the paper's examples and for students without time to calibrate). Value '' means raw; the
 * worker's profileById resolves the built-in id as well.
 */
export async function profilePicker(ctx: AppContext, opts: { selectedId?: string; testid?: string } = {}): Promise<HTMLSelectElement> {
  const profiles = await listProfiles(ctx.db);
  const el = h('select', { class: 'wide', testid: opts.testid ?? 'profile-picker', 'aria-label': t('profileLabel') },
    h('option', { value: '' }, t('raw')),
    profiles.map((p) => h('option', { value: p.id }, `${p.name} · ${formatDate(p.createdEpochMs)}`)),
    h('optgroup', { label: t('builtInProfiles') }, h('option', { value: PAPER_PROFILE_ID, testid: 'profile-option-paper' }, t('paperProfile'))));
  el.value = opts.selectedId ?? '';
  return el;
}

/** The profile a picker's value names (saved or built in), with its id; undefined for raw or a deleted one. */
export async function chosenProfile(ctx: AppContext, id: string): Promise<{ id: string; profile: CalibrationProfile } | undefined> {
  if (!id) return undefined;
  if (id === PAPER_PROFILE_ID) return { id, profile: paperProfile() };
  const stored = await getProfile(ctx.db, id);
  return stored ? { id: stored.id, profile: stored.profile } : undefined;
}
