import { wrap } from 'comlink';
import './ui/styles.css';
import { labDb, whenUpgradeBlocked } from './storage/db.ts';
import { DEFAULT_SETTINGS, loadSettings, saveSettings } from './storage/settings-store.ts';
import { recoverInterrupted } from './storage/session-store.ts';
import { detectPlatform } from './sensors/platform.ts';
import type { WorkerApi } from './worker/api.ts';
import type { AppContext } from './ui/context.ts';
import { mountShell, ROUTES, type Shell } from './ui/shell.ts';
import { matchRoute } from './ui/router.ts';
import { activateWaiting, createUpdateOffer } from './ui/update-offer.ts';
import { heldRecordingIds } from './ui/recording/session-locks.ts';
import { h } from './ui/dom.ts';
import { preferredLanguage, setLanguage } from './ui/i18n/i18n.ts';
import { tShell } from './ui/i18n/messages/shell.ts';
import { tStorage } from './ui/i18n/messages/storage.ts';
import { sayStorageFailure } from './ui/storage-words.ts';
import { errorWords } from './storage/errors.ts';

/** Wires storage, the worker, sensors' platform info and the UI shell together. */
async function boot(): Promise<void> {
  const app = document.getElementById('app')!;
  whenUpgradeBlocked(() => (app.textContent = tShell('upgradeBlocked')));
  // While the database opens (0.6 s cold on the VM after a big write, issue 18): the first
  // screen's chunk loads (for a session, Plotly too: shell.ts) and the worker compiles
  void matchRoute(ROUTES, location.hash)?.route.screen().catch(() => undefined);
  const worker = wrap<WorkerApi>(new Worker(new URL('./worker/worker.ts', import.meta.url), { type: 'module' }));
  const db = await labDb();
  const held = await heldRecordingIds().catch(() => new Set<string>());
  // Nothing here may stop the start on a failed write (issue 17, a full disk): the student must
  // get to the sessions to export and delete. A session recovery cannot mark stays as it is.
  const { recovered, notClosed } = await recoverInterrupted(db, (id) => held.has(id), Date.now());
  let jobs = 0;
  let toastTimer = 0;
  const ctx: AppContext = {
    db,
    worker,
    platform: detectPlatform(navigator.userAgent, navigator.maxTouchPoints ?? 0),
    settings: await loadSettings(db).catch(() => ({ ...DEFAULT_SETTINGS })),
    async saveSettings(patch) {
      // the app goes on with the new settings even when they cannot be stored (a full disk): it says so
      ctx.settings = { ...ctx.settings, ...patch };
      try {
        ctx.settings = await saveSettings(db, patch);
      } catch (e) {
        ctx.toast(sayStorageFailure(e), 'error');
      }
    },
    navigate(path) {
      location.hash = path;
    },
    toast(message, kind = 'info') {
      document.querySelector('.toast')?.remove();
      clearTimeout(toastTimer);
      const el = h('div', { class: `toast ${kind}`, role: kind === 'error' ? 'alert' : 'status', testid: 'toast' }, message);
      document.body.append(el);
      toastTimer = window.setTimeout(() => el.remove(), 4000);
    },
    recorder: null,
    nextJobId: () => ++jobs,
  };
  setLanguage(ctx.settings.language ?? preferredLanguage(navigator.languages ?? [navigator.language]));
  const shell = mountShell(app, ctx);
  if (recovered.length) ctx.toast(tShell('recovered', { n: recovered.length }));
  if (notClosed.length) shell.setBanner('storage', notClosedBanner(notClosed));
  registerServiceWorker(ctx, shell);
}

/** Recordings the start could not mark as ended: why, and the way to the sessions (export, delete). */
function notClosedBanner(notClosed: { full: boolean }[]): HTMLElement {
  const n = notClosed.length;
  const text = notClosed.some((x) => x.full) ? tStorage('notClosedFull', { n }) : tStorage('notClosed', { n });
  return h('div', { class: 'notice error banner', role: 'alert', testid: 'storage-banner' }, text, ' ',
    h('a', { href: '#/sessions', testid: 'storage-banner-sessions' }, tStorage('openSessions')));
}

/**
 * The service worker in 'prompt' mode (vite.config.ts): a new deployment waits until the student
 * takes it from the banner, which never offers a reload while a recording runs (update-offer.ts).
 */
function registerServiceWorker(ctx: AppContext, shell: Shell): void {
  // the build's version marker (VITE_BUILD_ID), for telling two deployments apart (e2e/update.spec.ts)
  document.documentElement.dataset.build = String(import.meta.env.VITE_BUILD_ID ?? '');
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  const offer = createUpdateOffer(ctx, shell);
  let registration: ServiceWorkerRegistration | undefined;
  void import('virtual:pwa-register').then(({ registerSW }) => registerSW({
    immediate: true,
    onRegisteredSW: (_url, r) => {
      registration = r;
    },
    onNeedRefresh: () => offer.ready(() => activateWaiting(registration)),
    // a new worker took over (another tab's Reload): never reload by ourselves, offer it
    onNeedReload: () => offer.ready(() => Promise.resolve()),
  }));
}

void boot().catch((e: unknown) => {
  const app = document.getElementById('app');
  if (app) app.textContent = tShell('cannotStart', { message: errorWords(e) });
});
