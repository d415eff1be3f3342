import type { CoreText } from '../text.ts';
import { ALLAN_TEXTS as T } from './texts.ts';
import { fitFiveTermModel, type FiveTermFit, type FitPoint } from './five-term-fit.ts';
import { coefficientUnits, FLOOR_FACTOR, NOISE_TERMS, TERM_MODELS, type NoiseTerm, type RateUnit } from './noise-terms.ts';
import { findFloor, findSlopeRegion, localSlopes, type SlopeRegion } from './slope-regions.ts';

/**
 * IMU noise identification from an Allan deviation curve (IEEE Std 952-1997 Annex C; the seed
 * paper's Table 2). Two methods: (a) slope regions found automatically, a line of the theoretical
 * slope fitted through the region and read at the term's τ (extrapolated only when the region
 * exists); (b) the weighted non-negative least-squares fit of the five-term model. A term is
 * reported only when the curve supports it, otherwise null = "not identifiable in this record".
 */

export interface Coefficient {
  value: number;
  unit: string;
  /** τ at which it is read, s (bias instability: the floor's τ). */
  tau_s: number;
  /** 1-sigma uncertainty, same unit. */
  uncertainty: number;
  method: 'slope-region' | 'wls-fit';
  /** τ range of the points it came from, s. */
  tau_range_s: [number, number];
}

export type Coefficients = Record<NoiseTerm, Coefficient | null>;

/** The curve as noise identification needs it (all arrays aligned by τ). */
export interface NoiseIdInput {
  tauS: number[];
  adev: number[];
  adevLow: number[];
  adevHigh: number[];
  reliable: boolean[];
}

/**
 * The paper's reading rule (Niu et al. 2015, Table 3): bias instability read at the bottom of
 * the curve's valley, B = σ_min / 0.664 at that τ. Shown beside the slope-region reading and the
 * five-term fit; null where the curve has no valley ("needs a longer record").
 */
export interface ValleyReading {
  value: number;
  unit: string;
  /** τ of the valley bottom, s. */
  tau_s: number;
  /** σ_min / 0.664 with σ_min's 1-sigma confidence, same unit. */
  uncertainty: number;
  /** σ_min itself (the curve's lowest reliable point), in the rate unit. */
  adev_min: number;
}

export interface NoiseIdResult {
  coefficients: Coefficients;
  /** The paper's reading rule: σ_min / 0.664 at the valley bottom, or null (no valley in this record). */
  valley_reading: ValleyReading | null;
  /** The five-term fit on its own (each term or null), for comparison on the screen. */
  fit: Coefficients;
  /** Local log-log slope of each reliable point (NaN-free: null where undefined), by τ. */
  slopes: { tau_s: number; slope: number | null }[];
  notes: CoreText[];
}

/** A fit-only term must carry this share of the model variance somewhere in the fitted range… */
const MIN_FIT_SHARE = 0.25;
/** …and be known to better than this relative uncertainty (its value must clearly exceed it)… */
const MAX_FIT_REL_UNCERTAINTY = 0.5;
/** …and leaving it out must worsen the fit by Δχ² ≥ 9 (a 3-sigma improvement). */
const MIN_FIT_DELTA_CHI2 = 9;

export function identifyNoise(curve: NoiseIdInput, unit: RateUnit): NoiseIdResult {
  const units = coefficientUnits(unit);
  const points: FitPoint[] = [];
  curve.tauS.forEach((t, i) => {
    if (curve.reliable[i] && curve.adev[i] > 0 && Number.isFinite(curve.adev[i])) {
      const rel = (curve.adevHigh[i] - curve.adevLow[i]) / (2 * curve.adev[i]);
      points.push({ tauS: t, adev: curve.adev[i], relSigma: Number.isFinite(rel) && rel > 0 ? rel : 0.5 });
    }
  });
  const notes: CoreText[] = [];
  const empty = Object.fromEntries(NOISE_TERMS.map((t) => [t, null])) as Coefficients;
  if (points.length < 3) {
    notes.push(T('tooFewPoints', { n: points.length }));
    return { coefficients: { ...empty }, valley_reading: null, fit: { ...empty }, slopes: [], notes };
  }
  const slopes = localSlopes(points);
  const fit = fitFiveTermModel(points);
  const fitCoefficients = fitToCoefficients(fit, units);
  const coefficients = { ...empty };
  for (const term of NOISE_TERMS) {
    const fromRegion = regionCoefficient(term, points, slopes, units[term]);
    const fromFit = fitCoefficients[term];
    const fitTerm = fit?.terms[term];
    // B only from a visible floor: a fitted constant under a still-falling curve is not a floor.
    const fitSupported =
      term !== 'bias_instability' &&
      !!fromFit &&
      !!fitTerm &&
      fitTerm.maxShare >= MIN_FIT_SHARE &&
      fitTerm.uncertainty < MAX_FIT_REL_UNCERTAINTY * fitTerm.value &&
      fitTerm.deltaChi2 >= MIN_FIT_DELTA_CHI2;
    coefficients[term] = fromRegion ?? (fitSupported ? fromFit : null);
    if (!fromRegion && fromFit && !fitSupported) {
      notes.push(
        T('fitNotSupported', {
          term: T(`term_${term}`),
          why: T(term === 'bias_instability' ? 'fitWhyFloor' : 'fitWhy', {
            value: fromFit.value.toPrecision(3),
            uncertainty: fromFit.uncertainty.toPrecision(2),
            unit: fromFit.unit,
            slope: TERM_MODELS[term].slope,
          }),
        }),
      );
    }
  }
  if (fit && fit.reducedChi2 > 4) notes.push(T('poorFit', { chi2: fit.reducedChi2.toFixed(1) }));
  return {
    coefficients,
    valley_reading: valleyReading(points, slopes, units.bias_instability),
    fit: fitCoefficients,
    slopes: points.map((p, i) => ({ tau_s: p.tauS, slope: Number.isFinite(slopes[i]) ? slopes[i] : null })),
    notes,
  };
}

/**
 * Largest |local slope| at a valley bottom: a white-noise line has −½ and a random-walk line +½;
 * 0.3 leaves room for the scatter of an octave-grid slope at the long-τ end (±0.1–0.2).
 */
export const VALLEY_SLOPE_LIMIT = 0.3;

/**
 * The paper's reading: the lowest reliable point is a valley bottom when it has reliable points on
 * both sides, the curve is not still falling there (|local slope| ≤ VALLEY_SLOPE_LIMIT), and either
 * the curve rises after it (a later, higher point whose lower confidence limit lies above the −½
 * white-noise line continued from σ_min) or it lies on the flat floor the slope-region detector
 * found. Then B = σ_min / 0.664 at that τ. Where the rise is within one point's scatter the rule
 * cannot tell a valley from a falling curve, and says so (null).
 */
export function valleyReading(points: FitPoint[], slopes: number[], unit: string): ValleyReading | null {
  if (points.length < 3) return null;
  let k = 0;
  for (let i = 1; i < points.length; i++) if (points[i].adev < points[k].adev) k = i;
  if (k === 0 || k === points.length - 1 || !(Math.abs(slopes[k]) <= VALLEY_SLOPE_LIMIT)) return null;
  const p = points[k];
  // it rises again: a later point above σ_min whose lower confidence limit lies above the white-noise
  // line (slope −½) continued from the minimum, so the curve is not just a falling one that dipped
  const rises = points.slice(k + 1).some((q) => q.adev > p.adev && q.adev * (1 - q.relSigma) > p.adev * Math.sqrt(p.tauS / q.tauS));
  const floor = findFloor(points, slopes);
  const onFloor = !!floor && k >= floor.region.start && k <= floor.region.end;
  if (!rises && !onFloor) return null;
  return { value: p.adev / FLOOR_FACTOR, unit, tau_s: p.tauS, uncertainty: (p.adev * p.relSigma) / FLOOR_FACTOR, adev_min: p.adev };
}

function regionCoefficient(term: NoiseTerm, points: FitPoint[], slopes: number[], unit: string): Coefficient | null {
  const model = TERM_MODELS[term];
  if (term === 'bias_instability') {
    const floor = findFloor(points, slopes);
    if (!floor) return null;
    const p = points[floor.minIndex];
    return {
      value: p.adev / FLOOR_FACTOR,
      unit,
      tau_s: p.tauS,
      uncertainty: (p.adev * p.relSigma) / FLOOR_FACTOR,
      method: 'slope-region',
      tau_range_s: range(points, floor.region),
    };
  }
  const region = findSlopeRegion(points, slopes, model.slope);
  if (!region) return null;
  // Line of fixed slope s through the region: ln C = weighted mean of ln σ − s ln τ (weights 1/u²).
  let sw = 0;
  let swc = 0;
  let bestU = Infinity;
  for (let i = region.start; i <= region.end; i++) {
    const u = points[i].relSigma;
    const w = 1 / (u * u);
    sw += w;
    swc += w * (Math.log(points[i].adev) - model.slope * Math.log(points[i].tauS));
    bestU = Math.min(bestU, u);
  }
  const value = Math.exp(swc / sw) * model.readTauS ** model.slope;
  // Overlapping points are strongly correlated: no √n gain, the best single point's uncertainty.
  return { value, unit, tau_s: model.readTauS, uncertainty: value * bestU, method: 'slope-region', tau_range_s: range(points, region) };
}

function range(points: FitPoint[], r: SlopeRegion): [number, number] {
  return [points[r.start].tauS, points[r.end].tauS];
}

function fitToCoefficients(fit: FiveTermFit | null, units: Record<NoiseTerm, string>): Coefficients {
  const out = {} as Coefficients;
  for (const term of NOISE_TERMS) {
    const t = fit?.terms[term];
    out[term] =
      fit && t
        ? {
            value: t.value,
            unit: units[term],
            tau_s: term === 'bias_instability' ? fit.floorTauS : TERM_MODELS[term].readTauS,
            uncertainty: t.uncertainty,
            method: 'wls-fit',
            tau_range_s: fit.tauRangeS,
          }
        : null;
  }
  return out;
}
