import { h } from '../dom.ts';
import { tReport as t } from '../i18n/messages/report.ts';
import { quantityInput } from '../components/quantity-input.ts';

/** The labs whose screens have no prediction step: the report page asks before it shows anything. */
export type FormLab = 'calibration' | 'leveling';

export const FIELDS = {
  calibration: [
    { key: 'accZBiasMgal', label: 'predAccZBiasInput', hint: 'predAccZBiasHint', unit: 'mGal', unitLabel: 'mGal', example: '-20 mg' },
    { key: 'gyroXBiasDph', label: 'predGyroXBiasInput', hint: 'predGyroXBiasHint', unit: 'deg/h', unitLabel: '°/h', example: '0.5 °/s' },
  ],
  leveling: [
    { key: 'pos1RollDeg', label: 'predPos1RollInput', hint: 'predPos1Hint', unit: 'deg', unitLabel: '°', example: '0.02 rad' },
    { key: 'pos1PitchDeg', label: 'predPos1PitchInput', hint: 'predPos1Hint', unit: 'deg', unitLabel: '°', example: '0.02 rad' },
  ],
} as const;

/**
 * The values typed in a prediction form's fields (in each field's unit), empty fields left out;
 * null when a field holds a problem (the field itself says what and where). Used by the report's
 * form and the results screens' (components/lab-predict.ts).
 */
export async function readPredictionInputs(inputs: readonly { key: string; field: { read(): Promise<{ kind: string; value?: number }> } }[]): Promise<Record<string, number> | null> {
  const values: Record<string, number> = {};
  for (const { key, field } of inputs) {
    const r = await field.read();
    if (r.kind === 'problem') return null;
    if (r.kind === 'value' && r.value !== undefined) values[key] = r.value;
  }
  return values;
}

/**
 * "Predict before you look": the calibration lab asks for the sign and size of the z
 * accelerometer bias (mGal) and the x gyro bias (°/h); the leveling lab for the roll and pitch
 * of pos1 (°). Resolves with the entered values, or null when skipped.
 */
export function reportPredictForm(lab: FormLab): { el: HTMLElement; answer: Promise<Record<string, number> | null> } {
  let done: (v: Record<string, number> | null) => void = () => undefined;
  const answer = new Promise<Record<string, number> | null>((r) => (done = r));
  // A number in the field's unit, or an expression with units read by mathjs (components/quantity-input.ts).
  const inputs = FIELDS[lab].map((f) => ({
    key: f.key,
    field: quantityInput({ id: `report-guess-${f.key}`, testid: `report-guess-${f.key}`, label: t(f.label), unit: f.unit, unitLabel: f.unitLabel, example: f.example, note: h('p', { class: 'muted' }, t(f.hint)) }),
  }));
  const problem = h('p', { role: 'alert', class: 'report-problem' });
  const submit = h('button', { class: 'primary grow', testid: 'report-predict-submit', onclick: async () => {
    problem.textContent = '';
    const values = await readPredictionInputs(inputs);
    if (!values) return; // a field says what is wrong, and where
    if (!Object.keys(values).length) {
      problem.textContent = t('predictEmpty');
      return;
    }
    done(values);
  } }, t('predictSubmit'));
  const skip = h('button', { class: 'grow', testid: 'report-predict-skip', onclick: () => done(null) }, t('predictSkip'));
  const el = h('div', { class: 'card stack no-print', testid: 'report-predict' },
    h('h3', {}, t('predictTitle')),
    h('p', {}, t(lab === 'calibration' ? 'predictIntroCalibration' : 'predictIntroLeveling')),
    inputs.map(({ field }) => field.el),
    problem,
    h('div', { class: 'row' }, submit, skip));
  return { el, answer };
}
