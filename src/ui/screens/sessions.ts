import type { Screen } from '../context.ts';
import { fmt, fmtBytes, fmtDuration, h, replaceChildren } from '../dom.ts';
import { recordDurationS } from '../../core/recording/duration.ts';
import { listSessions } from '../../storage/session-store.ts';
import type { SessionRecord } from '../../storage/schema.ts';
import { runImport } from './import-panel.ts';
import { formatDateTime } from '../i18n/i18n.ts';
import { tSessions as t } from '../i18n/messages/sessions.ts';
import { kindLabel, statusLabel } from '../components/labels.ts';
import { paperExamplesPanel } from '../components/paper-examples.ts';

/** Sessions list: name, kind, date, duration, rate, size; storage use; import a file. */
export const sessionsScreen: Screen = (root, ctx) => {
  const list = h('div', { testid: 'session-list' });
  const paper = paperExamplesPanel(ctx, () => void refresh());
  const storage = h('p', { class: 'muted', testid: 'storage-estimate' });
  const importStatus = h('div', { testid: 'import-status', role: 'status' });
  // one ZIP/CSV, or several files of one export at once; a second picker takes a whole folder
  const fileInput = h('input', { type: 'file', multiple: true, accept: '.csv,.zip,.txt,text/csv,application/zip', testid: 'import-file', class: 'sr-only', id: 'import-file' });
  const folderInput = h('input', { type: 'file', testid: 'import-folder', class: 'sr-only', id: 'import-folder' });
  folderInput.setAttribute('webkitdirectory', '');
  for (const input of [fileInput, folderInput]) {
    input.addEventListener('change', () => {
      const files = [...(input.files ?? [])];
      if (files.length) void importFiles(files.length === 1 && !files[0].webkitRelativePath ? files[0] : files);
      input.value = '';
    });
  }

  function importFiles(files: File | File[]) {
    void runImport(ctx, files, importStatus, () => void refresh());
  }

  async function refresh() {
    const sessions = await listSessions(ctx.db);
    replaceChildren(list, sessions.length === 0
      ? h('p', { class: 'muted' }, t('noSessions'))
      : sessions.map(row));
    if (sessions.length) prefetchSessionScreen();
    const est = await navigator.storage?.estimate?.().catch(() => null);
    replaceChildren(storage, est?.usage !== undefined
      ? est.quota
        ? t('storageUsedOf', { used: fmtBytes(est.usage), quota: fmtBytes(est.quota) })
        : t('storageUsed', { used: fmtBytes(est.usage) })
      : t('storagePrivate'));
  }

  function row(s: SessionRecord) {
    const duration = recordDurationS(s.sampleCount, s.firstTimeS, s.lastTimeS, s.sampleRateHz ? 1 / s.sampleRateHz : undefined); // last − first + T
    return h('a', { class: 'card', href: `#/session/${s.id}`, testid: 'session-row', 'data-session-id': s.id },
      h('div', { class: 'row' }, h('strong', { class: 'grow', testid: 'session-name', translate: 'no' }, s.name),
        h('span', { class: 'badge' }, kindLabel(s.kind)),
        s.status !== 'complete' ? h('span', { class: `badge ${s.status === 'interrupted' ? 'warn' : 'bad'}`, testid: 'session-status' }, statusLabel(s.status)) : null),
      h('div', { class: 'muted' },
        t('rowMeta', {
          date: formatDateTime(s.createdEpochMs),
          duration: fmtDuration(duration),
          rate: s.sampleRateHz ? `${fmt(s.sampleRateHz, 1)} Hz` : '—',
          n: s.sampleCount,
          size: fmtBytes(s.bytes),
        })));
  }

  root.append(
    h('h2', {}, t('title')),
    h('p', { class: 'muted' }, t('importFormats')),
    importStatus, list, storage,
    paper.el,
    // import and record: last, so that the sticky bar stays in view above the tab bar however
    // long the list (issue 15 #6)
    h('div', { class: 'row action-bar', testid: 'sessions-actions' },
      h('a', { class: 'button primary grow', href: '#/record' }, t('record')),
      h('label', { class: 'button grow', for: 'import-file', style: 'margin:0' }, t('importFile')), fileInput,
      h('label', { class: 'button grow', for: 'import-folder', style: 'margin:0' }, t('importFolder')), folderInput),
  );
  void refresh();
  return paper.stop;
};

/**
 * The likely next screen, a session and its plot, loaded while the student reads the list: the
 * session screen's chunk and Plotly (~1 MB to fetch, parse and run, ~0.2-0.4 s of a throttled
 * phone's main thread) once the page is idle, and Plotly's drawing code warmed by a small figure
 * off screen (warmChannelPlot), so a tap on a row waits for drawing its own data only
 * (issue 18 row 1b). Once per page; a direct link to a session loads them with its route (shell.ts).
 */
let prefetched = false;
function prefetchSessionScreen(): void {
  if (prefetched) return;
  prefetched = true;
  const load = () => void Promise.all([import('./session-detail.ts'), import('../plots/channel-plot.ts').then((m) => m.warmChannelPlot())])
    .then(() => performance.mark('sessions:prefetched')) // read by the bench (bench/browser/app-open.ts)
    .catch(() => undefined); // offline without the chunks: the route loads them, or says so, on the tap
  if ('requestIdleCallback' in window) requestIdleCallback(load, { timeout: 2000 });
  else setTimeout(load, 300); // Safari: no requestIdleCallback
}
