import { DataError } from '../errors.ts';
import type { Gap, Recording } from '../recording/recording.ts';
import { DEG_PER_RAD, STANDARD_GRAVITY_MPS2 } from '../units.ts';
import { assembleRecording, type StreamInfo } from './assemble.ts';
import type { SourceUnit } from './columns.ts';
import { numberCell } from './delimited.ts';
import type { ParsedEntry, PhyphoxStream } from './entry.ts';
import { mergeOntoAccTimes } from './merge.ts';
import { IMPORT_TEXTS as T } from './texts.ts';

/**
 * phyphox exports (docs/formats.md) → one six-channel Recording.
 *
 * - Streams are found by their header (axis letter + unit), in every CSV of the ZIP or in the one
 *   bare CSV. An accelerometer WITH gravity and a gyroscope are both needed: a single-sensor
 *   export (e.g. "Acceleration with g" alone) is refused with a message saying so, unless one
 *   file holds both (a custom experiment).
 * - A gravity-free ("Linear Acceleration") stream is refused when it is the only accelerometer.
 * - Pauses (meta/time.csv): experiment time continues across a pause, i.e. it does not count the
 *   paused wall time. Each PAUSE→START pair adds the wall time that experiment time did not
 *   count, lost = (system_START − system_PAUSE) − (exp_START − exp_PAUSE) ≥ 0, to every later
 *   sample, and the span becomes a gap with reason 'pause'. Times are thus seconds of wall
 *   clock since START (also right if a phyphox version lets experiment time run on: lost = 0).
 * - meta/device.csv: deviceBrand + deviceModel → meta.device; `<sensor> Resolution` (the
 *   quantization step) and `<sensor> Name` → meta.extra. An iOS export gets
 *   `warning_gyro_bias_corrected` (CoreMotion's gyro rate is bias-corrected).
 */
export function assemblePhyphox(entries: ParsedEntry[], fileName: string, isZip: boolean): Recording {
  const streams = entries.flatMap((e) => e.phyphox);
  const where = (s: PhyphoxStream) => (isZip ? s.file : fileName);
  for (const s of streams) {
    if (s.timeS.length === 0) {
      throw new DataError({ file: inZip(fileName, s.file, isZip), text: T('noValidRowsSkipped', { sensor: label(s), skipped: s.skippedRows }) });
    }
  }
  const acc = largest(streams.filter((s) => s.group.kind === 'acc'));
  const gyro = largest(streams.filter((s) => s.group.kind === 'gyro'));
  if (!acc) throw missingAcc(entries, streams, fileName, isZip);
  if (!gyro) {
    throw new DataError({ file: fileName, text: T('onlyAccelerometer', { file: where(acc) }) });
  }
  const device = table(entries, 'meta/device.csv');
  const time = table(entries, 'meta/time.csv');
  const { pauses, startEpochMs } = readTimeTable(time?.table, time?.separator !== ',');
  const accT = shiftForPauses(acc.timeS.toArray(), pauses);
  const gyroT = shiftForPauses(gyro.timeS.toArray(), pauses);
  const accScale = acc.group.unit === 'g' ? STANDARD_GRAVITY_MPS2 : 1;
  const gyroScale = gyro.group.unit === 'rad/s' ? DEG_PER_RAD : 1;
  const raw = {
    acc: { time: accT, x: acc.xyz[0].toArray(), y: acc.xyz[1].toArray(), z: acc.xyz[2].toArray() },
    gyro: { time: gyroT, x: gyro.xyz[0].toArray(), y: gyro.xyz[1].toArray(), z: gyro.xyz[2].toArray() },
  };
  const merged = mergeOntoAccTimes(raw.acc, raw.gyro, { accScale, gyroScale });
  const props = deviceProperties(device?.table);
  const ios = /apple/i.test(props.get('deviceBrand') ?? '') || /iphone|ipad/i.test(props.get('deviceModel') ?? '') ||
    (props.size === 0 && entries.some((e) => e.iosStyle));
  const extra = deviceExtra(props);
  extra.platform = ios ? 'ios' : props.size ? 'android' : 'unknown';
  const first = entries.find((e) => e.kind === 'phyphox');
  extra.separator = first?.separator === '\t' ? 'tab' : (first?.separator ?? ',');
  extra.decimal_mark = entries.some((e) => e.decimalComma) ? 'comma' : 'point';
  extra.pauses = String(pauses.length);
  if (ios) {
    extra.warning_gyro_bias_corrected = T('warnGyroBiasCorrected').text; // English in meta; describeImport gives the CoreText
  }
  const ignored = entries.filter((e) => e.kind === 'ignored' || e.kind === 'empty').map((e) => e.name);
  if (ignored.length && isZip) extra.ignored_files = ignored.join(' | ');
  const brandModel = [props.get('deviceBrand'), props.get('deviceModel')].filter(Boolean).join(' ');
  return assembleRecording({
    importFormat: isZip ? 'phyphox-zip' : 'phyphox-csv',
    sourceFormat: 'phyphox',
    fileName,
    merged,
    acc: info(acc, accT, where(acc)),
    gyro: info(gyro, gyroT, where(gyro)),
    accScale,
    gyroScale,
    timeS: merged.time,
    raw,
    sourceToS: (t) => t,
    gaps: pauses.map((p) => ({ startS: p.startS, endS: p.endS, reason: 'pause' }) as Gap),
    zeroEpochMs: startEpochMs,
    meta: {
      name: fileName.replace(/\.(zip|csv|txt)$/i, ''),
      ...(brandModel ? { device: brandModel } : {}),
      sensorSource: `phyphox: ${where(acc)} [${acc.group.names.join(', ')}] + ${where(gyro)} [${gyro.group.names.join(', ')}]`,
      accSignFlipped: false,
    },
    extra,
  });
}

const inZip = (zip: string, entry: string, isZip: boolean) => (isZip ? `${zip}/${entry}` : zip);
const label = (s: PhyphoxStream) => T(s.group.kind === 'gyro' ? 'sensor_gyroscope' : 'sensor_accelerometer');

function largest(s: PhyphoxStream[]): PhyphoxStream | undefined {
  return s.reduce<PhyphoxStream | undefined>((best, x) => (!best || x.timeS.length > best.timeS.length ? x : best), undefined);
}

function info(s: PhyphoxStream, time: Float64Array, file: string): StreamInfo {
  return {
    file,
    columns: s.group.names,
    unit: s.group.unit as SourceUnit,
    samples: s.timeS.length,
    timeToS: 1,
    time,
    skippedRows: s.skippedRows,
    duplicateRows: s.duplicateRows,
  };
}

function missingAcc(entries: ParsedEntry[], streams: PhyphoxStream[], fileName: string, isZip: boolean): DataError {
  const linear = streams.find((s) => s.group.kind === 'linacc');
  if (linear) {
    return new DataError({ file: inZip(fileName, linear.file, isZip), text: T('linearAcceleration') });
  }
  const gyro = streams.find((s) => s.group.kind === 'gyro');
  if (gyro) {
    return new DataError({ file: fileName, text: T('onlyGyroscope', { file: isZip ? gyro.file : fileName }) });
  }
  const empty = entries.find((e) => e.kind === 'empty');
  if (empty && entries.length <= 3) {
    return new DataError({ file: inZip(fileName, empty.name, isZip), text: T('emptyNoHeader') });
  }
  const headers = entries.filter((e) => e.kind !== 'table').map((e) => `${e.name}: ${e.header.slice(0, 6).join(', ') || '(empty)'}`);
  return new DataError({ file: fileName, text: T('noAccColumns', { found: headers.join('; ') || T('noCsvFiles') }) });
}

function table(entries: ParsedEntry[], name: string): ParsedEntry | undefined {
  return entries.find((e) => e.kind === 'table' && e.name.toLowerCase().endsWith(name));
}

interface Pause {
  /** Experiment time at PAUSE / START, s. */
  pauseExpS: number;
  resumeExpS: number;
  lostS: number;
  /** The gap in wall-clock seconds since START. */
  startS: number;
  endS: number;
}

/** Pauses and the epoch of START from meta/time.csv (`event, experiment time, system time, …`). */
export function readTimeTable(rows: string[][] | undefined, decimalComma: boolean): { pauses: Pause[]; startEpochMs?: number } {
  const pauses: Pause[] = [];
  if (!rows || rows.length < 2) return { pauses };
  const num = (c: string | undefined) => numberCell(c ?? '', decimalComma) ?? NaN;
  const events = rows.slice(1).map((r) => ({ ev: (r[0] ?? '').toUpperCase(), exp: num(r[1]), sys: num(r[2]) }));
  const start = events.find((e) => e.ev === 'START');
  // phyphox writes system time as Unix seconds; accept milliseconds too
  const sysS = (v: number) => (v > 1e11 ? v / 1000 : v);
  const startEpochMs = start && Number.isFinite(start.sys) ? sysS(start.sys) * 1000 : undefined;
  let offset = 0;
  for (let i = 0; i + 1 < events.length; i++) {
    const p = events[i];
    const r = events[i + 1];
    if (p.ev !== 'PAUSE' || r.ev !== 'START') continue;
    const wall = sysS(r.sys) - sysS(p.sys);
    const lostS = Number.isFinite(wall) ? Math.max(0, wall - (r.exp - p.exp)) : 0;
    const startS = p.exp + offset;
    offset += lostS;
    pauses.push({ pauseExpS: p.exp, resumeExpS: r.exp, lostS, startS, endS: r.exp + offset });
  }
  return { pauses, startEpochMs };
}

/** Add the wall time lost in each earlier pause to every sample after it (in place). */
export function shiftForPauses(timeS: Float64Array, pauses: Pause[]): Float64Array {
  if (pauses.length === 0) return timeS;
  let k = 0;
  let offset = 0;
  for (let i = 0; i < timeS.length; i++) {
    while (k < pauses.length && timeS[i] > pauses[k].pauseExpS) offset += pauses[k++].lostS;
    timeS[i] += offset;
  }
  return timeS;
}

function deviceProperties(rows: string[][] | undefined): Map<string, string> {
  const m = new Map<string, string>();
  for (const r of rows?.slice(1) ?? []) if (r[0]) m.set(r[0], r[1] ?? '');
  return m;
}

function deviceExtra(props: Map<string, string>): Record<string, string> {
  const extra: Record<string, string> = {};
  const slug = (s: string) => s.trim().toLowerCase().replace(/[^a-z0-9]+/g, '_');
  for (const [k, v] of props) {
    const m = /^(.+?)\s+(Resolution|Name|Vendor|Range)$/i.exec(k);
    if (m) extra[`${slug(m[1])}_${m[2].toLowerCase()}`] = v;
    else if (/^device/i.test(k)) extra[`phyphox_${k}`] = v;
  }
  return extra;
}
