import type { AllanResult } from '../../../core/allan/analyze.ts';
import { h } from '../../dom.ts';
import { sayText } from '../../i18n/core-text.ts';
import { currentLanguage, formatNumber } from '../../i18n/i18n.ts';
import { tAllan as t, type AllanKey } from '../../i18n/messages/allan.ts';
import { sig } from './coef-table.ts';
import { SENSOR_AXES, type Sensor } from './allan-tables.ts';
import { fill, userText } from './i18n-helpers.ts';

const READINGS: [AllanKey, AllanKey][] = [
  ['readQTerm', 'readQ'], ['readNTerm', 'readN'], ['readBTerm', 'readB'], ['readKTerm', 'readK'], ['readRTerm', 'readR'],
];

/** Which point gives which coefficient, in which unit (IEEE 952 Annex C; the paper's Table 2). */
export function readingsCard(): HTMLElement {
  return h('section', { class: 'card', testid: 'allan-readings' },
    h('h3', {}, t('readingsTitle')),
    h('ul', {}, READINGS.map(([sym, text]) => h('li', {}, h('strong', {}, t(sym)), ' — ', t(text)))),
    h('p', { class: 'muted' }, t('readingsPlot')));
}

/** The paper's guiding questions, with this record's numbers where they help. */
export function questionsCard(result: AllanResult): HTMLElement {
  const hasFloor = (s: Sensor) => SENSOR_AXES[s].some((a) => result.axes[a].coefficients.bias_instability !== null);
  const step = SENSOR_AXES.gyro.map((a) => result.axes[a].rounding?.step).find((v) => v !== undefined);
  return h('section', { class: 'card', testid: 'allan-questions' },
    h('h3', {}, t('questionsTitle')),
    h('ol', {},
      h('li', {}, t('q1', {
        gyro: t(hasFloor('gyro') ? 'q1GyroFloor' : 'q1GyroNoFloor'),
        acc: t(hasFloor('acc') ? 'q1AccFloor' : 'q1AccNoFloor'),
        hours: sig(result.span.duration_s / 3600, 2),
      })),
      h('li', {}, step !== undefined ? t('q2Rounded', { step }) : t('q2Chrome')),
      h('li', {}, t('q3')),
      h('li', {}, t('q4'))));
}

const ESTIMATOR_KEY: Record<AllanResult['estimator'], AllanKey> = { overlapping: 'estimatorOverlapping', standard: 'estimatorStandard' };
const GRID_KEY: Record<string, AllanKey> = { octave: 'gridOctave', decade: 'gridDecade', dense: 'gridDense', all: 'gridAll' };

/** The analysis notes (span, resampling, rounding, fit): the notes come from src/core, in English. */
export function notesCard(result: AllanResult): HTMLElement {
  const s = result.span;
  const axisNotes = (Object.keys(result.axes) as (keyof AllanResult['axes'])[]).flatMap((n) => result.axes[n].notes.map((x) => `${n}: ${sayText(x)}`));
  const grid = Array.isArray(result.taus) ? t('gridList') : GRID_KEY[result.taus] ? t(GRID_KEY[result.taus]) : String(result.taus);
  return h('section', { class: 'card', testid: 'allan-notes' },
    h('h3', {}, t('notesTitle')),
    h('p', { testid: 'allan-span-used' }, fill(t('spanUsed'), {
      from: formatNumber(Math.abs(s.start_s) < 0.05 ? 0 : s.start_s, 1),
      to: formatNumber(s.end_s, 1),
      hours: sig(s.duration_s / 3600, 3),
      samples: s.samples,
      rate: sig(result.sample_rate_hz, 4),
      estimator: t(ESTIMATOR_KEY[result.estimator]),
      grid,
      data: result.calibration ? fill(t('compensatedWith'), { name: userText(result.calibration) }) : t('rawData'),
    })),
    h('ul', {}, result.notes.map((n) => h('li', {}, sentence(sayText(n))))),
    axisNotes.length ? h('details', {}, h('summary', {}, t('notesPerAxis', { n: axisNotes.length })), h('ul', {}, axisNotes.map((n) => h('li', {}, n)))) : null);
}

/** A note as a sentence: capital and full stop in English, '。' in Chinese. */
export const sentence = (x: string): string => {
  if (!x) return x;
  if (currentLanguage() !== 'en') return /[。！？.]$/.test(x) ? x : `${x}。`;
  return x[0].toUpperCase() + x.slice(1) + (/[.!?]$/.test(x) ? '' : '.');
};
