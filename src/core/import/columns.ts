/**
 * Column matching for phyphox headers by axis letter + unit, never by exact strings
 * (docs/formats.md): Android `"Acceleration x (m/s^2)"`, iOS `"X (m/s^2)"`, gyro
 * `"Gyroscope x (rad/s)"` / `"X (rad/s)"`, time `"Time (s)"`. A file may hold one sensor or
 * several (a custom experiment): every (unit, x/y/z) triple becomes one sensor group.
 */
export type SensorKind = 'acc' | 'linacc' | 'gyro';

/** Unit of a group's values as written in the file. */
export type SourceUnit = 'm/s^2' | 'g' | 'rad/s' | 'deg/s';

export interface SensorGroup {
  kind: SensorKind;
  unit: SourceUnit;
  /** Column indices of x, y, z. */
  index: [number, number, number];
  /** Header cells of x, y, z (for messages and provenance). */
  names: [string, string, string];
}

export interface ColumnMap {
  /** Index of the time column in seconds. */
  timeIndex: number;
  groups: SensorGroup[];
  /** True when the header looks like phyphox iOS (`X (m/s^2)`: an axis letter with no quantity). */
  iosStyle: boolean;
}

const UNIT_RE = /\(([^)]*)\)\s*$/;

/** The unit inside the trailing parentheses, normalised; undefined when there is none. */
export function unitOf(cell: string): string | undefined {
  const m = UNIT_RE.exec(cell);
  if (!m) return undefined;
  return m[1].replace(/\s+/g, '').replace('²', '^2').replace('°', 'deg').toLowerCase();
}

/** The axis letter x/y/z standing as its own word in the name part, or undefined. */
export function axisOf(cell: string): 'x' | 'y' | 'z' | undefined {
  const name = cell.replace(UNIT_RE, '').trim();
  const m = /(?:^|[\s_-])([xyzXYZ])(?:$|[\s_-])/.exec(name);
  return m ? (m[1].toLowerCase() as 'x' | 'y' | 'z') : undefined;
}

function sourceUnit(u: string | undefined): SourceUnit | undefined {
  if (u === 'm/s^2' || u === 'm/s2' || u === 'ms^-2') return 'm/s^2';
  if (u === 'rad/s') return 'rad/s';
  if (u === 'deg/s') return 'deg/s';
  if (u === 'g') return 'g';
  return undefined;
}

const isLinear = (s: string) => /linear|without\s*g|no\s*gravity/i.test(s);

/**
 * Map a phyphox header to time + sensor groups. `fileName` helps to spot a gravity-free file
 * whose iOS header (`X (m/s^2)`) does not say "Linear" (its file is "Linear Accelerometer.csv").
 * Returns undefined when there is no time column in seconds.
 */
export function mapColumns(cells: string[], fileName: string): ColumnMap | undefined {
  const timeIndex = cells.findIndex((c) => /^time\b/i.test(c) && unitOf(c) === 's');
  if (timeIndex < 0) return undefined;
  const byKey = new Map<string, { unit: SourceUnit; linear: boolean; idx: number[]; names: string[] }>();
  let iosStyle = false;
  cells.forEach((cell, i) => {
    if (i === timeIndex) return;
    const unit = sourceUnit(unitOf(cell));
    const axis = axisOf(cell);
    if (!unit || !axis) return;
    const name = cell.replace(UNIT_RE, '').trim();
    if (name.length === 1) iosStyle = true;
    const linear = isLinear(name);
    const key = `${unit}|${linear}`;
    const g = byKey.get(key) ?? { unit, linear, idx: [-1, -1, -1], names: ['', '', ''] };
    const a = 'xyz'.indexOf(axis);
    if (g.idx[a] < 0) {
      g.idx[a] = i;
      g.names[a] = cell;
    }
    byKey.set(key, g);
  });
  const fileLinear = isLinear(fileName);
  const groups: SensorGroup[] = [];
  for (const g of byKey.values()) {
    if (g.idx.some((k) => k < 0)) continue; // an incomplete triple is not a sensor
    const rate = g.unit === 'rad/s' || g.unit === 'deg/s';
    const kind: SensorKind = rate ? 'gyro' : g.linear || fileLinear ? 'linacc' : 'acc';
    groups.push({
      kind,
      unit: g.unit,
      index: g.idx as [number, number, number],
      names: g.names as [string, string, string],
    });
  }
  return { timeIndex, groups, iosStyle };
}
