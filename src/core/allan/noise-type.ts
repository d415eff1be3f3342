/**
 * Power-law noise identification per τ, for choosing the EDF of each Allan point:
 * S_y(f) ∝ f^α with α = 2 (white phase) … −2 (random-walk frequency).
 *
 * - Lag-1 autocorrelation method, W. J. Riley & C. A. Greenhall, "Power law noise identification
 *   using the lag 1 autocorrelation", 18th EFTF (2004), eq. 2 and §3 (also allantools
 *   `autocorr_noise_id`, aewallin/allantools allantools/ci.py): needs ≥ 30 averaged points.
 * - Below 30 averages the estimate is too noisy: the α of the previous (shorter) τ is carried
 *   over when there is one. This reproduces Stable32's α on every row of the reference files
 *   (tests/fixtures/allan), where the B1 ratio on 4–19 averages did not.
 * - With no previous τ, the B1 bias-function ratio (Barnes 1974; NIST SP 1065 §5.6); B1 cannot
 *   tell α = 2 from α = 1 (that needs R(n), i.e. the modified variance): both read as α = 1.
 */

const MIN_ACF_POINTS = 30; // Riley & Greenhall 2004: "N ≥ 30" for the lag-1 ACF to be usable
/**
 * At most this many averages enter the ACF: its standard error ≈ 1/√L = 0.004, far below the 0.25
 * spacing of the decision thresholds, and an 8-hour 100 Hz record stays cheap at small m.
 */
const MAX_ACF_POINTS = 1 << 16;

/** Length of a scratch array for identifyNoiseTypeFromPhase (the most averages the ACF uses). */
export const ACF_SCRATCH_LENGTH = MAX_ACF_POINTS;

export interface NoiseType {
  /** Integer power-law exponent α, clamped to [-2, 2] (the range the Allan variance converges for). */
  alpha: number;
  /** The estimate before rounding (ACF method) or the B1 ratio's α. */
  alphaEstimate: number;
  method: 'lag1-acf' | 'carried' | 'b1-ratio';
}

/** Averages of y over consecutive blocks of m samples (a new Float64Array, at most `cap` blocks). */
function blockAverages(y: ArrayLike<number>, m: number, cap = Infinity): Float64Array {
  const L = Math.min(cap, Math.floor(y.length / m));
  const out = new Float64Array(L);
  for (let k = 0, i = 0; k < L; k++) {
    let s = 0;
    for (let j = 0; j < m; j++, i++) s += y[i];
    out[k] = s / m;
  }
  return out;
}

/** Removes the least-squares line in place (Riley & Greenhall: frequency data are detrended, deg 1). */
function detrendLinear(z: Float64Array, n: number): void {
  const tMean = (n - 1) / 2;
  let zMean = 0;
  for (let i = 0; i < n; i++) zMean += z[i];
  zMean /= n;
  let stz = 0;
  let stt = 0;
  for (let i = 0; i < n; i++) {
    stz += (i - tMean) * (z[i] - zMean);
    stt += (i - tMean) * (i - tMean);
  }
  const slope = stt > 0 ? stz / stt : 0;
  for (let i = 0; i < n; i++) z[i] -= zMean + slope * (i - tMean);
}

/** Lag-1 autocorrelation r1 = Σ(z_i − z̄)(z_{i+1} − z̄) / Σ(z_i − z̄)² (Riley & Greenhall eq. 2). */
export function lag1Autocorrelation(z: ArrayLike<number>, n = z.length): number {
  let mean = 0;
  for (let i = 0; i < n; i++) mean += z[i];
  mean /= n;
  let num = 0;
  let den = 0;
  for (let i = 0; i < n; i++) {
    const a = z[i] - mean;
    den += a * a;
    if (i + 1 < n) num += a * (z[i + 1] - mean);
  }
  return den > 0 ? num / den : NaN;
}

/**
 * Noise type of rate series `y` at averaging factor m (Allan variance: at most dmax = 2
 * differencings). Returns null when the signal has no variation at this τ.
 */
export function identifyNoiseType(y: ArrayLike<number>, m: number, previousAlpha?: number): NoiseType | null {
  return noiseTypeOfAverages(blockAverages(y, m, MAX_ACF_POINTS), previousAlpha);
}

/**
 * The same from the phase x of phaseFromRate (nRate + 1 points): block averages are phase
 * differences, (x[(k+1)m] − x[km]) / (m·τ0) minus the mean — O(N/m) instead of O(N) per τ.
 */
export function identifyNoiseTypeFromPhase(x: Float64Array, nRate: number, m: number, previousAlpha?: number, scratch?: Float64Array): NoiseType | null {
  const L = Math.min(MAX_ACF_POINTS, Math.floor(nRate / m));
  // `scratch` (≥ ACF_SCRATCH_LENGTH) holds the averages instead of a new array per τ (issue 18:
  // 20 τ × six axes of up to 512 kB each for 8 hours); they are all written before they are read
  const z = scratch && scratch.length >= L ? scratch.subarray(0, L) : new Float64Array(L);
  for (let k = 0; k < L; k++) z[k] = (x[(k + 1) * m] - x[k * m]) / m; // τ0 scale: irrelevant to the ACF
  return noiseTypeOfAverages(z, previousAlpha);
}

function noiseTypeOfAverages(z: Float64Array, previousAlpha?: number): NoiseType | null {
  let n = z.length;
  if (n < 3) return null;
  if (n < MIN_ACF_POINTS) {
    if (previousAlpha !== undefined) return { alpha: previousAlpha, alphaEstimate: previousAlpha, method: 'carried' };
    return b1NoiseType(z);
  }
  detrendLinear(z, n);
  const dmax = 2;
  for (let d = 0; ; d++) {
    const r1 = lag1Autocorrelation(z, n);
    if (!Number.isFinite(r1)) return null;
    const rho = r1 / (1 + r1);
    if (rho < 0.25 || d >= dmax) {
      const alphaEstimate = -2 * (rho + d);
      const alpha = clampAlpha(-Math.round(2 * rho) - 2 * d);
      return { alpha, alphaEstimate, method: 'lag1-acf' };
    }
    for (let i = 0; i + 1 < n; i++) z[i] = z[i + 1] - z[i]; // difference in place
    n--;
  }
}

function clampAlpha(a: number): number {
  return Math.max(-2, Math.min(2, a));
}

/** Expected B1 = (standard variance)/(Allan variance) for N points and τ-exponent μ (Barnes 1974). */
export function b1Theory(N: number, mu: number): number {
  if (mu === 2) return (N * (N + 1)) / 6;
  if (mu === 1) return N / 2;
  if (mu === 0) return (N * Math.log(N)) / (2 * (N - 1) * Math.log(2));
  if (mu === -1) return 1;
  if (mu === -2) return (N * N - 1) / (1.5 * N * (N - 1));
  return (N * (1 - N ** mu)) / (2 * (N - 1) * (1 - 2 ** mu));
}

function b1NoiseType(z: Float64Array): NoiseType | null {
  const n = z.length;
  let mean = 0;
  for (let i = 0; i < n; i++) mean += z[i];
  mean /= n;
  let v = 0;
  let a = 0;
  for (let i = 0; i < n; i++) {
    v += (z[i] - mean) ** 2;
    if (i + 1 < n) a += (z[i + 1] - z[i]) ** 2;
  }
  const variance = v / (n - 1);
  const avar = a / (2 * (n - 1));
  if (!(avar > 0)) return null;
  const b1 = variance / avar;
  // μ (σ² ∝ τ^μ) from −2 up to 1; pick the band between geometric-mean boundaries.
  let mu = -2;
  for (const next of [-1, 0, 1]) {
    if (b1 > Math.sqrt(b1Theory(n, next) * b1Theory(n, next - 1))) mu = next;
  }
  const alpha = mu === -2 ? 1 : -mu - 1;
  return { alpha, alphaEstimate: alpha, method: 'b1-ratio' };
}
