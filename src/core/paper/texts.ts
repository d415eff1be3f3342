import { defineCoreTexts } from '../text.ts';

/**
 * What the app says about the reference paper (Niu et al. 2015; numbers in niu2015.ts, their SI
 * values in paper-units.ts): the reading of Table 3's units, the built-in profile, the drift
 * reasons and Table 7's course text (src/core/text.ts; Chinese in ui/i18n/messages/core-paper.ts).
 */
export const PAPER_TEXTS = defineCoreTexts('paper', {
  citation: 'Niu et al. 2015, Educ. Sci. 5, 26–46',
  paperExample: "the paper's example (iPhone 4, 2015)",
  unitsReading:
    'Table 3 prints its white noise without the radical sign ("deg/ h", "m/s/ h"). Read as °/√h the ' +
    'gyro values would be about 50× the L3G4200D data sheet (0.03 °/s/√Hz); read as °/h/√Hz, ' +
    "94.2–123.1 °/h/√Hz = 0.026–0.034 °/s/√Hz, they agree with it and with the paper's remark that " +
    'they fit Table 1, so Inertial Lab uses °/h/√Hz and (m/s)/h/√Hz.',
  // the built-in calibration profile (paper-units.ts paperProfile)
  profileName: "iPhone 4 (the paper's Tables 4 and 5)",
  profileDevice: 'iPhone 4 tested in Niu et al. 2015 (not your phone)',
  profileProvenance:
    "the paper's Tables 4 and 5 (Niu et al. 2015), converted once: mGal × 1e-5 → m/s², °/h ÷ 3600 → °/s, " +
    'ppm × 1e-6 → M = I + S + N (row = output axis). Not a calibration of your phone; no gravity given, ' +
    "so the lab's gravity (WGS-84 at its location) is used.",
  // Section 3.4: the paper's three reasons for the drift left after compensation
  reasonInstability: 'instability of the errors (temperature)',
  reasonNoise: 'sensor noise',
  reasonAttitude: 'attitude errors that project gravity into the horizontal channels',
  // Table 7: objectives and the two halves of each course
  courseObjectives_allan: 'the principle of the Allan method; identify the stochastic error terms and their parameters',
  courseFirst_allan: 'get familiar with the Allan package, draw the Allan plots',
  courseSecond_allan: 'pick out the main error components and determine their parameters',
  courseObjectives_calibration: 'sensor error and compensation models; the six-position calibration of deterministic errors',
  courseFirst_calibration: 'data collection',
  courseSecond_calibration: 'calculate the sensor errors',
  courseObjectives_leveling: 'the leveling algorithm; the attitude angles',
  courseFirst_leveling: 'data collection',
  courseSecond_leveling: 'calculate roll and pitch',
  courseObjectives_drift: 'the effect of IMU compensation; the INS solution; drift features',
  courseFirst_drift: 'collect IMU data and compensate the errors',
  courseSecond_drift: 'compute attitude, velocity, position with raw and compensated data',
  // Section 5: the four steps of every course
  step1: 'contents, objectives, theory, terms',
  step2: 'real-world scenarios',
  step3: 'procedure, then students design and run the experiment',
  step4: 'students predict the results before processing, then compare',
});

export type PaperTextKey = keyof typeof PAPER_TEXTS.en;
