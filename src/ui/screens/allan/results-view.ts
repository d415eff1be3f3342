import type { AllanSessionResult } from '../../../worker/api-allan.ts';
import { h, replaceChildren } from '../../dom.ts';
import { sayText } from '../../i18n/core-text.ts';
import type { CoreText } from '../../../core/text.ts';
import { allanPlotText, plotAllan } from '../../plots/allan-plot.ts';
import { plotToPng } from '../../plots/plotly.ts';
import { safeFileName, shareOrDownload } from '../../share.ts';
import { tAllan as t } from '../../i18n/messages/allan.ts';
import { coefficientsCsv, curvesCsv, dominantShortTau, SENSOR_AXES, termLabel, type Sensor, type ShortTauGuess } from './allan-tables.ts';
import { coefficientTable } from './coef-table.ts';
import { datasheetCard } from './datasheet-view.ts';
import { notesCard, questionsCard, readingsCard, sentence } from './explain.ts';
import { fill, userText } from './i18n-helpers.ts';
import { guessLabel } from './prediction.ts';
import { allanPaperView } from '../../paper/paper-model.ts';
import { paperPanel } from '../../paper/paper-panel.ts';

const sensorTitle = (s: Sensor): string => t(s === 'acc' ? 'sensorAcc' : 'sensorGyro');
const SENSOR_UNIT: Record<Sensor, string> = { acc: 'm/s²', gyro: '°/s' };

export interface AllanResultsInput {
  value: AllanSessionResult;
  guess: ShortTauGuess | null;
  toast(message: string, kind?: 'info' | 'error'): void;
}

/** Everything after a run: notes, prediction vs result, plot + table per sensor, data sheet, questions, exports. */
export function renderAllanResults(box: HTMLElement, input: AllanResultsInput): void {
  const { value } = input;
  const r = value.result;
  let sensor: Sensor = 'acc';
  let plotEl: HTMLElement | null = null;
  let plotSeq = 0;
  const plotBox = h('div', { testid: 'allan-plot' });
  const tableBox = h('div', { testid: 'allan-table-box' });
  const toggles = (['acc', 'gyro'] as const).map((s) =>
    h('button', { class: 'grow', testid: `allan-show-${s}`, 'aria-pressed': String(s === sensor), onclick: () => show(s) }, sensorTitle(s)));

  async function show(s: Sensor) {
    sensor = s;
    toggles.forEach((b, i) => b.setAttribute('aria-pressed', String((['acc', 'gyro'] as const)[i] === s)));
    replaceChildren(tableBox, coefficientTable(r, s));
    const mine = ++plotSeq;
    replaceChildren(plotBox, h('p', { class: 'muted' }, t('drawing')));
    const holder = h('div');
    const el = await plotAllan(holder, SENSOR_AXES[s].map((a) => ({ name: a.slice(-1), axis: r.axes[a] })), allanPlotText(sensorTitle(s), SENSOR_UNIT[s]));
    if (mine !== plotSeq) return;
    replaceChildren(plotBox, holder);
    plotEl = el;
  }

  const base = `${value.sessionName} allan`;
  const exportsRow = h('div', { class: 'row' },
    h('button', { class: 'primary grow', testid: 'allan-export-curves', onclick: async () => {
      await shareOrDownload(new Blob([curvesCsv(r)], { type: 'text/csv' }), safeFileName(`${base} curves`, 'csv'));
    } }, t('exportCurves')),
    h('button', { class: 'primary grow', testid: 'allan-export-coefficients', onclick: async () => {
      await shareOrDownload(new Blob([coefficientsCsv(r)], { type: 'text/csv' }), safeFileName(`${base} coefficients`, 'csv'));
    } }, t('exportCoefficients')),
    h('button', { class: 'grow', testid: 'allan-export-png', onclick: async () => {
      if (!plotEl) return input.toast(t('plotLoading'));
      await shareOrDownload(await plotToPng(plotEl), safeFileName(`${base} ${sensor}`, 'png'));
    } }, t('exportPlot')));

  const moved = motionNotice(r.notes);
  box.dataset.jobComputeS = String(value.jobComputeS); // for the bench (bench/browser/allan-run.ts)
  box.dataset.state = moved ? 'moved' : 'still';
  replaceChildren(box,
    h('h3', { testid: 'allan-results-title' }, fill(t('resultsTitle'), { name: userText(value.sessionName) })),
    moved,
    predictionVerdict(input),
    h('div', { class: 'row allan-toggle', role: 'group', 'aria-label': t('sensorGroup') }, toggles),
    plotBox,
    h('p', { class: 'muted' }, t('barsNote')),
    h('h3', {}, t('coefficients')),
    tableBox,
    exportsRow,
    paperPanel(allanPaperView(r), 'allan-paper'),
    notesCard(r),
    datasheetCard(r, value.truth),
    readingsCard(),
    questionsCard(r));
  void show(sensor);
}

/**
 * The analysed span contains motion (the core's stillness note, stillness/checks.ts): said first
 * and loudly, as the drift and leveling screens do; the note itself stays in the notes.
 */
function motionNotice(notes: readonly CoreText[]): HTMLElement | null {
  const note = notes.find((n) => n.code === 'stillness.allanMoved');
  const where = note?.params.moved;
  if (!note || typeof where !== 'object') return null;
  return h('div', { class: 'notice error', role: 'alert', testid: 'allan-motion' },
    h('strong', {}, t('motionTitle')), ' ', sentence(sayText(where)), ' ', t('motionPick'));
}

/** The student's prediction beside what the analysis identified at short τ, per sensor. */
function predictionVerdict({ value, guess }: AllanResultsInput): HTMLElement {
  const r = value.result;
  const lines = (['acc', 'gyro'] as const).map((s) => {
    const found = dominantShortTau(r, s);
    const rounding = SENSOR_AXES[s].some((a) => r.axes[a].rounding?.dominates_white_noise);
    const match = guess !== null && found === guess;
    return h('li', { testid: `allan-verdict-${s}` },
      found ? t('verdictFound', { sensor: sensorTitle(s), term: termLabel(found) }) : t('verdictNone', { sensor: sensorTitle(s) }),
      rounding ? t('verdictRounding') : '',
      t(guess !== null ? (match ? 'verdictMatch' : 'verdictMiss') : 'verdictEnd'));
  });
  return h('div', { class: 'card', testid: 'allan-verdict' },
    h('p', {}, h('strong', {}, t('yourPrediction')), guess ? guessLabel(guess) : t('skipped')),
    h('ul', {}, lines));
}
