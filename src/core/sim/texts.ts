import { defineCoreTexts } from '../text.ts';

/** What the virtual phone (presets, examples, scenarios) says to the user (src/core/text.ts; Chinese in ui/i18n/messages/core-sim.ts). */
export const SIM_TEXTS = defineCoreTexts('sim', {
  unitsNote:
    'Accelerometer: bias and bias instability in mGal (1 mGal = 1e-5 m/s² ≈ 1.02 µg), velocity random walk ' +
    'in m/s/√h (÷ 60 → m/s²·√s; a datasheet density in µg/√Hz is read as the same N), rate random walk in ' +
    'mGal/√h, ramp in mGal/h. Gyro: bias and bias instability in °/h (÷ 3600 → °/s), angle random walk in ' +
    '°/√h (÷ 60 → °/s·√s), rate random walk in °/h/√h, ramp in °/h². Scale factors and non-orthogonalities in ppm ' +
    '(M = I + S + N, row = output axis, column = input axis). Bias instability B is the flicker coefficient: ' +
    'the Allan deviation floor is 0.664·B. Quantization steps are in the recorded units (m/s², °/s).',
  iphone4Title: 'iPhone 4 (Niu et al. 2015, Tables 1, 3, 4, 5)',
  iphone4Provenance:
    'Niu et al. 2015, Tables 1, 3, 4, 5 (Educ. Sci. 5, 26–46): bias, scale factor and non-orthogonality exactly ' +
    'Tables 4 and 5; white noise Table 3 read as °/h/√Hz and (m/s)/h/√Hz, the data-sheet reading ' +
    '(94.2/106.3/123.1 °/h/√Hz = ARW 1.57/1.77/2.05 °/√h; 5.7/6.1/7.7 (m/s)/h/√Hz = VRW 0.095/0.102/0.128 (m/s)/√h; ' +
    'read as °/√h the gyro noise would be 50× the L3G4200D data sheet); accelerometer bias instability Table 3 ' +
    '(25/30/35 mGal); Table 1 resolution as rounding (1 mg and 0.07 °/s per digit); 100 Hz, the paper\'s logging app. ' +
    'Our choices, not the paper\'s: gyro bias instability 0.5 °/h (small enough that 8 h show no valley, as the paper ' +
    'found) and an accelerometer rate random walk that turns the curves up after their floor within 8 h, so they have ' +
    'the valley bottoms the paper read (34/41/47 mGal/√h).',
  currentTitle: 'Typical current phone',
  currentProvenance:
    'documented plausible values, not measurements: noise densities of the order given in data sheets of ' +
    'current consumer 6-axis IMUs (≈ 80 µg/√Hz, ≈ 0.004 °/s/√Hz); bias, scale and misalignment after ' +
    'factory calibration of the order seen in phones (tens of mg, ~0.1–0.5 °/s, 0.1–1 %).',
  chromeTitle: 'Typical current phone in Chrome (0.1 m/s², 0.1 °/s rounding)',
  chromeProvenance: '{base} Rounding steps as Chrome applies them (docs/platform.md).',
  idealTitle: 'Ideal sensor (no errors)',
  idealProvenance: 'exact by construction: b = 0, M = I, no noise, no quantization.',
  exAllanTitle: 'Allan variance: 2 h static (virtual iPhone 4)',
  exAllanDescription: 'Phone face up on a table for two hours, 60 Hz, with the late frames of a browser. Open it in the Allan screen.',
  exCalibrationTitle: 'Six-position calibration with 360° turns',
  exCalibrationDescription: 'x/y/z up and down, 30 s each, then a full turn each way about each axis.',
  exLevelingTitle: 'Initial leveling: six tilt poses',
  exLevelingDescription: 'Six still poses with known roll and pitch (pos1 … pos6), 30 s each.',
  exDriftTitle: 'Drift test: 120 s still',
  exDriftDescription: 'Quasi-level, still for two minutes: integrate it and watch position and attitude drift.',
  exPaperAllanTitle: 'The paper’s Allan test: 8 h static (iPhone 4, 100 Hz)',
  exPaperAllanDescription:
    'As in Niu et al. 2015: face up on a stable platform for 8 hours at 100 Hz, at the Wuhan lab’s latitude ' +
    '(30.53° N), with the paper’s iPhone 4. Timestamps of the sensor’s own clock, as the paper’s logging app ' +
    'wrote them (no browser late frames). 2.88 million samples, generated on this phone when you first open it.',
  exPaperCalibrationTitle: 'The paper’s six-position calibration: 7 min per position, 2π turns',
  exPaperCalibrationDescription:
    'As in Niu et al. 2015: x, y and z up and down for 7 min each, then one full turn (2π) ccw and cw about ' +
    'x, y and z; 100 Hz on the sensor’s own clock (no browser late frames), the paper’s iPhone 4 at the Wuhan lab.',
  exPaperLevelingTitle: 'The paper’s initial leveling: roll 10°, 20°, 30°, 4 min each',
  exPaperLevelingDescription:
    'The three turntable tilts of Table 6: roll 10.0254°, 20.0254° and 30.0254° at pitch −0.3826°, 4 min each ' +
    '(pos1 … pos3); 100 Hz on the sensor’s own clock (no browser late frames), the paper’s iPhone 4.',
  exPaperDriftTitle: 'The paper’s drift test: 2 min static on a level platform',
  exPaperDriftDescription:
    'As in Niu et al. 2015: z up on a level platform (y axis north) for 2 min at 100 Hz on the sensor’s own ' +
    'clock (no browser late frames): run the INS with raw and with compensated data and compare the drift.',
});
