import { onAnyRecorderChange } from './recording/recorder-events.ts';
import type { AppContext } from './context.ts';
import { h, replaceChildren } from './dom.ts';
import { matchRoute, type Route } from './router.ts';
import { currentLanguage, onLanguageChange, setLanguage } from './i18n/i18n.ts';
import { tShell } from './i18n/messages/shell.ts';
import { guideLink } from './guides/link.ts';

/** Routes; each screen module loads lazily so the first load stays small. */
export const ROUTES: Route[] = [
  { pattern: '', title: 'appName', tab: 'home', screen: async () => (await import('./screens/home.ts')).homeScreen },
  { pattern: 'record', title: 'routeRecord', guide: 'intro', tab: 'record', screen: async () => (await import('./screens/record.ts')).recordScreen },
  { pattern: 'sessions', title: 'routeSessions', tab: 'sessions', screen: async () => (await import('./screens/sessions.ts')).sessionsScreen },
  // Plotly (~1 MB) asked beside the screen's chunk, not after its module graph loads (issue 18)
  { pattern: 'session/:id', title: 'routeSession', tab: 'sessions', screen: async () => (void import('./plots/plotly.ts').then((m) => m.loadPlotly()), (await import('./screens/session-detail.ts')).sessionDetailScreen) },
  { pattern: 'level', title: 'routeLevel', guide: 'leveling', tab: 'record', screen: async () => (await import('./screens/leveling/level-screen.ts')).levelScreen },
  { pattern: 'leveling/:sessionId', title: 'routeLevelResults', guide: 'leveling', tab: 'sessions', screen: async () => (await import('./screens/leveling/results-screen.ts')).levelingResultsScreen },
  { pattern: 'drift', title: 'routeDrift', guide: 'drift', tab: 'home', screen: async () => (await import('./screens/drift/drift-screen.ts')).driftScreen },
  { pattern: 'drift/:sessionId', title: 'routeDrift', guide: 'drift', tab: 'sessions', screen: async () => (await import('./screens/drift/drift-screen.ts')).driftScreen },
  { pattern: 'calibrate', title: 'routeCalibrate', guide: 'calibration', tab: 'record', screen: async () => (await import('./screens/calibration/wizard-screen.ts')).calibrateScreen },
  { pattern: 'calibration/:sessionId', title: 'routeCalibrationResults', guide: 'calibration', tab: 'sessions', screen: async () => (await import('./screens/calibration/results-screen.ts')).calibrationResultsScreen },
  { pattern: 'profiles', title: 'routeProfiles', tab: 'settings', screen: async () => (await import('./screens/calibration/profiles-screen.ts')).profilesScreen },
  { pattern: 'allan', title: 'routeAllan', guide: 'allan', tab: 'home', screen: async () => (await import('./screens/allan/allan-screen.ts')).allanScreen },
  { pattern: 'allan/:sessionId', title: 'routeAllan', guide: 'allan', tab: 'sessions', screen: async () => (await import('./screens/allan/allan-screen.ts')).allanScreen },
  { pattern: 'virtual-phone', title: 'routeVirtualPhone', tab: 'settings', screen: async () => (await import('./screens/virtual-phone.ts')).virtualPhoneScreen },
  { pattern: 'guides', title: 'routeGuides', tab: 'home', screen: async () => (await import('./screens/guides/guides-screen.ts')).guidesScreen },
  { pattern: 'guide/:id', title: 'routeGuide', tab: 'home', screen: async () => (await import('./screens/guides/guide-screen.ts')).guideScreen },
  { pattern: 'report/:lab/:sessionId', title: 'routeReport', tab: 'sessions', screen: async () => (await import('./screens/report/report-screen.ts')).reportScreen },
  { pattern: 'lecturer', title: 'routeLecturer', tab: 'settings', screen: async () => (await import('./screens/lecturer/lecturer-screen.ts')).lecturerScreen },
  { pattern: 'course', title: 'routeCourse', tab: 'settings', screen: async () => (await import('./screens/lecturer/course-screen.ts')).courseScreen },
  { pattern: 'projector', title: 'routeProjector', tab: 'home', screen: async () => (await import('./screens/lecturer/projector-screen.ts')).projectorScreen },
  { pattern: 'class', title: 'routeClass', tab: 'settings', screen: async () => (await import('./screens/lecturer/class-screen.ts')).classScreen },
  { pattern: 'settings', title: 'routeSettings', tab: 'settings', screen: async () => (await import('./screens/settings.ts')).settingsScreen },
];

/** Any hash no route matches (a mistyped or cut-off link): says so, with the way home. */
const NOT_FOUND: Route = {
  pattern: '',
  title: 'routeNotFound',
  screen: async () => (root, _ctx, params) => {
    root.append(h('div', { class: 'notice error', testid: 'not-found', role: 'alert' },
      h('h2', {}, tShell('notFoundTitle')),
      h('p', {}, tShell('notFoundBody'), ' ', h('code', { translate: 'no', testid: 'not-found-hash' }, params.hash)),
      h('a', { class: 'button primary', href: '#/', testid: 'not-found-home' }, tShell('notFoundHome'))));
  },
};

const TABS: [string, string, 'tabHome' | 'tabRecord' | 'tabSessions' | 'tabSettings'][] = [
  ['home', '#/', 'tabHome'],
  ['record', '#/record', 'tabRecord'],
  ['sessions', '#/sessions', 'tabSessions'],
  ['settings', '#/settings', 'tabSettings'],
];

/** What main.ts may do with the mounted shell. */
export interface Shell {
  /** Show (or with null remove) a banner under the header: app-wide news such as a full disk or an update. */
  setBanner(id: string, content: HTMLElement | null): void;
}

/**
 * Header (with the language switch), banners, main outlet and bottom tab bar (thumb reach,
 * one-handed); mounts the routed screen, and mounts it again when the language changes.
 */
export function mountShell(app: HTMLElement, ctx: AppContext): Shell {
  const title = h('h1', {});
  const recBadge = h('a', { href: '#/record', testid: 'recording-indicator', hidden: true });
  const langBtn = h('button', { class: 'lang', testid: 'language-switch', onclick: () => {
    const next = currentLanguage() === 'en' ? 'zh-CN' : 'en';
    setLanguage(next);
    void ctx.saveSettings({ language: next });
  } });
  const main = h('main', { id: 'main', tabindex: '-1' });
  const tabs = h('nav', { class: 'tabs' }, TABS.map(([id, href]) => h('a', { href, 'data-tab': id, testid: `tab-${id}` })));
  const banners = h('div', { class: 'banners', testid: 'banners' });
  replaceChildren(app, h('header', { class: 'bar' }, title, recBadge, langBtn), banners, main, tabs);

  const label = () => {
    title.textContent = tShell('appName');
    langBtn.textContent = tShell('switchLanguage');
    // The accessible name starts with the visible word (WCAG 2.5.3, label in name).
    langBtn.setAttribute('aria-label', `${tShell('switchLanguage')}: ${tShell('switchLanguageLabel')}`);
    tabs.setAttribute('aria-label', tShell('sections'));
    tabs.querySelectorAll('a').forEach((a, i) => (a.textContent = tShell(TABS[i][2])));
  };

  let unmount: (() => void) | void;
  let generation = 0;
  const show = async () => {
    const gen = ++generation;
    const m = matchRoute(ROUTES, location.hash) ?? { route: NOT_FOUND, params: { hash: location.hash } };
    const screen = await m.route.screen();
    if (gen !== generation) return;
    if (typeof unmount === 'function') unmount();
    replaceChildren(main);
    label();
    document.title = m.route.title === 'appName' ? tShell('appName') : `${tShell(m.route.title)} · ${tShell('appName')}`;
    for (const a of tabs.querySelectorAll('a')) {
      if (a.dataset.tab === m.route.tab) a.setAttribute('aria-current', 'page');
      else a.removeAttribute('aria-current');
    }
    showBadge();
    if (m.route.guide) main.append(h('div', { class: 'row guide-row' }, guideLink(m.route.guide)));
    unmount = screen(main, ctx, m.params);
    // The document scrolls, not main: a new screen opens at its top (issue 15 #7: Settings opened
    // at the Record screen's scrollY). A language switch re-mounts the same screen: stay there.
    if (navigated) window.scrollTo(0, 0);
    navigated = false;
  };
  let navigated = true;
  /** The REC badge; the calibration wizard's recording leads back to the wizard (issue 15 #1). */
  const showBadge = () => {
    const wizard = ctx.recorder?.kind === 'calibration';
    recBadge.hidden = ctx.recorder?.state !== 'recording';
    recBadge.setAttribute('href', wizard ? '#/calibrate' : '#/record');
    recBadge.textContent = tShell(wizard ? 'recordingWizard' : 'recording');
  };
  // Several screens start recorders (record, wizard, leveling, projector) and a recording
  // outlives its screen: every recorder's start and stop updates the badge.
  onAnyRecorderChange(showBadge);
  window.addEventListener('hashchange', () => {
    navigated = true;
    void show();
  });
  onLanguageChange(() => void show());
  void show();
  return {
    setBanner(id, content) {
      banners.querySelector(`[data-banner="${id}"]`)?.remove();
      if (!content) return;
      content.dataset.banner = id;
      banners.append(content);
    },
  };
}
