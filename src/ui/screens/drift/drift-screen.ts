import { proxy } from 'comlink';
import type { AppContext, Screen } from '../../context.ts';
import { fmtDuration, h, replaceChildren } from '../../dom.ts';
import { recordTarget } from '../../recording/record-target.ts';
import { tDrift as t, type DriftKey } from '../../i18n/messages/drift.ts';
import { fill } from '../allan/i18n-helpers.ts';
import { sayFailure } from '../../i18n/core-text.ts';
import type { CalibrationProfile } from '../../../core/calibration/profile.ts';
import { getSession } from '../../../storage/session-store.ts';
import { savePrediction } from '../../../storage/prediction-store.ts';
import { driftSetupForm, type DriftSetup } from './setup-form.ts';
import { predictForm } from './predict-form.ts';
import { renderResults } from './results-view.ts';
import { chosenProfile } from '../../components/profile-picker.ts';

/**
 * Experiment 4, the drift test (the paper's §3.4): a still session through a strapdown INS, raw
 * and calibrated side by side in the worker; the student predicts first, then compares.
 */
export const driftScreen: Screen = (root, ctx, params) => {
  let alive = true;
  let running: number | null = null;
  const setupBox = h('div');
  const runBox = h('div', { testid: 'drift-run-box' });
  const resultBox = h('div', { testid: 'drift-results' });
  const duration = fmtDuration(recordTarget('drift', ctx.settings)!.seconds); // the course's length, or 2 min
  root.append(
    h('h2', {}, t('title')),
    h('p', { class: 'muted' }, t('intro', { duration })),
    setupBox, runBox, resultBox);

  void (async () => {
    const form = await driftSetupForm(ctx, params.sessionId);
    if (!alive) return;
    if (!form) {
      replaceChildren(setupBox, h('div', { class: 'notice', testid: 'drift-no-sessions' }, fill(t('noSessions', { duration }), {
        record: h('a', { href: '#/record?kind=drift' }, t('linkRecord')),
        home: h('a', { href: '#/' }, t('linkHome')),
      })));
      return;
    }
    const problem = h('div', { role: 'alert', testid: 'drift-problem' });
    const run = h('button', { class: 'primary wide', testid: 'drift-run', onclick: () => {
      const setup = form.read();
      if ('problem' in setup) return replaceChildren(problem, h('div', { class: 'notice error' }, setup.problem));
      replaceChildren(problem);
      void start(setup, run);
    } }, t('run'));
    setupBox.append(form.el, problem, run);
  })();

  async function start(setup: DriftSetup, run: HTMLButtonElement) {
    const jobId = ctx.nextJobId();
    running = jobId;
    run.disabled = true;
    replaceChildren(resultBox);
    let userCancelled = false;
    const bar = h('progress', { max: 1, value: 0, 'aria-label': t('progressLabel'), testid: 'drift-progress' });
    const phase = h('p', { class: 'muted', role: 'status' }, t('starting'));
    const cancel = h('button', { class: 'danger', testid: 'drift-cancel', onclick: () => {
      userCancelled = true;
      cancel.disabled = true;
      phase.textContent = t('cancelling');
      void ctx.worker.cancel(jobId);
    } }, t('cancel'));
    const form = predictForm(await profileForHint(ctx, setup));
    replaceChildren(runBox, h('div', { class: 'card stack' }, phase, bar, cancel), form.el);
    const res = await ctx.worker.driftSession(setup.sessionId, setup.request, jobId, proxy((f: number, p?: string) => {
      bar.value = f;
      if (p && !userCancelled) phase.textContent = t('integrating', { phase: PHASE_KEY[p] ? t(PHASE_KEY[p]) : p, pct: Math.round(f * 100) });
    }));
    if (!alive || running !== jobId) return;
    running = null;
    run.disabled = false;
    // A cancel that arrives after the last sample still counts: the student asked to stop.
    if (userCancelled || (!res.ok && res.cancelled)) {
      return replaceChildren(runBox, h('div', { class: 'notice', testid: 'drift-cancelled' }, t(res.ok ? 'cancelledLate' : 'cancelled')));
    }
    if (!res.ok) return replaceChildren(runBox, h('div', { class: 'notice error', testid: 'drift-error' }, sayFailure(res)));
    replaceChildren(runBox.firstElementChild!, h('p', { class: 'notice ok', testid: 'drift-done' }, t('done')));
    const student = await form.answer;
    if (student) void savePrediction(ctx.db, { lab: 'drift', sessionId: setup.sessionId, values: { ...student } });
    if (!alive) return;
    replaceChildren(runBox);
    renderResults(resultBox, { res: res.value, student, sessionName: setup.sessionName, holdHeight: !!setup.request.holdHeight, toast: ctx.toast });
    void import('../../report/report-link.ts').then((m) => resultBox.append(m.reportLink('drift', setup.sessionId)));
    resultBox.scrollIntoView({ block: 'start' });
  }

  return () => {
    alive = false;
    if (running !== null) void ctx.worker.cancel(running);
  };
};

/** The worker's progress phases (src/worker/api-drift.ts). */
const PHASE_KEY: Record<string, DriftKey> = {
  'reading the session': 'phaseReading',
  'raw run': 'phaseRaw',
  'compensated run': 'phaseCompensated',
  done: 'phaseDone',
};

/** The chosen profile's biases for the prediction hint (null for raw or when unreadable). */
async function profileForHint(ctx: AppContext, setup: DriftSetup): Promise<CalibrationProfile | null> {
  const p = setup.request.profile;
  try {
    if (p.kind === 'stored') return (await chosenProfile(ctx, p.id))?.profile ?? null;
    if (p.kind === 'truth') {
      const text = (await getSession(ctx.db, setup.sessionId))?.meta.extra?.truth;
      return text ? (JSON.parse(text) as CalibrationProfile) : null;
    }
  } catch {
    // a broken truth string only loses the hint; the worker reports the real problem
  }
  return null;
}
