import type { Mat3, Vec3 } from '../calibration/profile.ts';
import type { CoreText } from '../text.ts';
import { SIM_TEXTS as T } from './texts.ts';
import { dpsPerRootHzToDegPerRootH, microGPerRootHzToMpsPerRootH, type SimPreset } from './spec.ts';

/**
 * Built-in sensor presets, in the paper's units (spec.ts). Plain objects: `getPreset(name)` returns
 * a fresh copy to edit.
 */
const v3 = (x: number, y: number, z: number): Vec3 => [x, y, z];
const zero3 = (): Vec3 => [0, 0, 0];
const offDiag = (xy: number, xz: number, yx: number, yz: number, zx: number, zy: number): Mat3 => [
  [0, xy, xz],
  [yx, 0, yz],
  [zx, zy, 0],
];

const UNITS_NOTE = T('unitsNote').text;

/**
 * iPhone 4. The paper's Tables 1, 3, 4 and 5 could not be retrieved while this was written, so
 * these are NOT the paper's numbers: they are phone-grade values of the order reported for
 * that generation of MEMS parts (noise densities of the kind given in the data sheets of the
 * STMicroelectronics LIS331DLH accelerometer and L3G4200D gyro that teardowns reported in the
 * iPhone 4: 218 µg/√Hz and 0.03 °/s/√Hz), with deterministic errors of typical phone size.
 */
export const IPHONE4_PAPER: SimPreset = {
  name: 'iphone4-paper',
  title: T('iphone4Title').text,
  provenance: T('iphone4Provenance').text,
  unitsNote: UNITS_NOTE,
  accel: {
    biasMgal: v3(-12000, 9000, 26000),
    scalePpm: v3(7000, -4000, 11000),
    nonOrthPpm: offDiag(3000, -2000, 1500, 2500, -3500, 1000),
    vrwMpsPerRootH: v3(...([218, 218, 240].map(microGPerRootHzToMpsPerRootH) as Vec3)),
    biasInstabilityMgal: v3(150, 150, 220),
    rrwMgalPerRootH: v3(20, 20, 30),
    rampMgalPerH: zero3(),
    quantStepMps2: zero3(),
  },
  gyro: {
    biasDph: v3(3600, -2500, 1800),
    scalePpm: v3(9000, -6000, 12000),
    nonOrthPpm: offDiag(4000, -3000, 2000, 5000, -2500, 3500),
    arwDegPerRootH: v3(...([0.03, 0.03, 0.03].map(dpsPerRootHzToDegPerRootH) as Vec3)),
    biasInstabilityDph: v3(40, 45, 35),
    rrwDphPerRootH: v3(30, 30, 30),
    rampDphPerH: zero3(),
    quantStepDps: zero3(),
  },
};

/** A current mid-range phone (IMU of the LSM6DSO / BMI26x class), full precision (Safari/Firefox). */
export const CURRENT_PHONE: SimPreset = {
  name: 'current-phone',
  title: T('currentTitle').text,
  provenance: T('currentProvenance').text,
  unitsNote: UNITS_NOTE,
  accel: {
    biasMgal: v3(3000, -4500, 6000),
    scalePpm: v3(2500, -1500, 3000),
    nonOrthPpm: offDiag(1000, -800, 600, 900, -1200, 500),
    vrwMpsPerRootH: v3(...([80, 80, 90].map(microGPerRootHzToMpsPerRootH) as Vec3)),
    biasInstabilityMgal: v3(40, 40, 60),
    rrwMgalPerRootH: v3(5, 5, 8),
    rampMgalPerH: zero3(),
    quantStepMps2: zero3(),
  },
  gyro: {
    biasDph: v3(720, -1080, 360),
    scalePpm: v3(3000, -2000, 4000),
    nonOrthPpm: offDiag(1500, -1000, 800, 1200, -900, 1100),
    arwDegPerRootH: v3(...([0.004, 0.004, 0.004].map(dpsPerRootHzToDegPerRootH) as Vec3)),
    biasInstabilityDph: v3(6, 7, 5),
    rrwDphPerRootH: v3(4, 4, 4),
    rampDphPerH: zero3(),
    quantStepDps: zero3(),
  },
};

/** The same phone as delivered by Chrome: rounded to 0.1 m/s² and 0.1 °/s (docs/platform.md). */
export const CURRENT_PHONE_CHROME: SimPreset = {
  ...clonePreset(CURRENT_PHONE),
  name: 'current-phone-chrome',
  title: T('chromeTitle').text,
  provenance: T('chromeProvenance', { base: T('currentProvenance') }).text,
};
CURRENT_PHONE_CHROME.accel.quantStepMps2 = v3(0.1, 0.1, 0.1);
CURRENT_PHONE_CHROME.gyro.quantStepDps = v3(0.1, 0.1, 0.1);

export const IDEAL_SENSOR: SimPreset = {
  name: 'ideal',
  title: T('idealTitle').text,
  provenance: T('idealProvenance').text,
  unitsNote: UNITS_NOTE,
  accel: {
    biasMgal: zero3(),
    scalePpm: zero3(),
    nonOrthPpm: offDiag(0, 0, 0, 0, 0, 0),
    vrwMpsPerRootH: zero3(),
    biasInstabilityMgal: zero3(),
    rrwMgalPerRootH: zero3(),
    rampMgalPerH: zero3(),
    quantStepMps2: zero3(),
  },
  gyro: {
    biasDph: zero3(),
    scalePpm: zero3(),
    nonOrthPpm: offDiag(0, 0, 0, 0, 0, 0),
    arwDegPerRootH: zero3(),
    biasInstabilityDph: zero3(),
    rrwDphPerRootH: zero3(),
    rampDphPerH: zero3(),
    quantStepDps: zero3(),
  },
};

export const PRESETS: readonly SimPreset[] = [IPHONE4_PAPER, CURRENT_PHONE, CURRENT_PHONE_CHROME, IDEAL_SENSOR];
export const PRESET_NAMES: readonly string[] = PRESETS.map((p) => p.name);

type PresetTextField = 'title' | 'provenance' | 'unitsNote';

/** The built-in presets' words as catalogue texts (their English is the presets' own strings). */
const BUILTIN_TEXTS: Record<string, Record<PresetTextField, CoreText>> = {
  'iphone4-paper': { title: T('iphone4Title'), provenance: T('iphone4Provenance'), unitsNote: T('unitsNote') },
  'current-phone': { title: T('currentTitle'), provenance: T('currentProvenance'), unitsNote: T('unitsNote') },
  'current-phone-chrome': { title: T('chromeTitle'), provenance: T('chromeProvenance', { base: T('currentProvenance') }), unitsNote: T('unitsNote') },
  ideal: { title: T('idealTitle'), provenance: T('idealProvenance'), unitsNote: T('unitsNote') },
};

/**
 * A preset's title, provenance or units note as a catalogue text (for the UI to say in the
 * user's language); null when the preset is not built in or its words were changed (then its
 * own string is all there is).
 */
export function presetText(p: Pick<SimPreset, 'name' | PresetTextField>, field: PresetTextField): CoreText | null {
  const ct = BUILTIN_TEXTS[p.name]?.[field];
  return ct && ct.text === p[field] ? ct : null;
}

/** A fresh, editable copy of a built-in preset; undefined for an unknown name. */
export function getPreset(name: string): SimPreset | undefined {
  const p = PRESETS.find((x) => x.name === name);
  return p ? clonePreset(p) : undefined;
}

/** Deep copy of a preset (plain numbers and strings only; core has no structuredClone type). */
export function clonePreset(p: SimPreset): SimPreset {
  return JSON.parse(JSON.stringify(p)) as SimPreset;
}
