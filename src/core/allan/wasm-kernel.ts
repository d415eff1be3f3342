import { instantiateCoreWasm } from '../wasm-module.ts';
import { OVERLAPPING_SUMS_WASM } from './overlapping-sums-wasm.ts';

/**
 * The overlapping Allan kernel in WebAssembly SIMD (overlapping-sums.wat), with the JS kernel of
 * allan-deviation.ts as the fallback where WebAssembly or its SIMD is missing (iOS before 16.4) or
 * refused (a CSP without 'wasm-unsafe-eval'). Both give the same bits (tests/core/allan/wasm-kernel).
 *
 * The phase array lives in the module's memory: `allanScratch` hands out a Float64Array view of
 * it, the caller fills it (phaseFromRate) and `wasmOverlappingSums` reads it in place, no copy.
 * One instance per thread (each worker and the CLI's helper thread load their own).
 */

interface WasmMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}

interface KernelExports {
  memory: WasmMemory;
  overlappingSums(x: number, nPhase: number, ms: number, count: number, out: number): void;
  phase32(y: number, n: number, tau0S: number, x: number): void;
  phase64(y: number, n: number, tau0S: number, x: number): void;
}

let kernel: KernelExports | null | undefined;
let onBlock: ((fraction: number) => void) | undefined;
let plain: Float64Array | undefined;

/** The instance, or null when this engine cannot run it (then the JS kernel runs). */
function instance(): KernelExports | null {
  if (kernel !== undefined) return kernel;
  kernel = instantiateCoreWasm<KernelExports>(OVERLAPPING_SUMS_WASM, { env: { progress: (f: number) => onBlock?.(f) } });
  return kernel;
}

/** For tests: run as an engine without WebAssembly would (true), or load it again (false). */
export function disableWasmKernelForTests(disabled: boolean): void {
  kernel = disabled ? null : undefined;
  plain = undefined;
}

/** True when the WebAssembly kernel runs on this engine. */
export function wasmKernelAvailable(): boolean {
  return instance() !== null;
}

const align = (bytes: number) => Math.ceil(bytes / 16) * 16;

/**
 * Where things sit in the module's memory for a phase of `nPhase` values (x at 0): the rate
 * samples (room for doubles) after it, then the averaging factors and their sums.
 */
function layout(nPhase: number, mCount: number) {
  const yAt = align(nPhase * 8);
  const msAt = 2 * yAt;
  const outAt = msAt + align(mCount * 4);
  return { yAt, msAt, outAt, end: outAt + mCount * 8 };
}

/**
 * A Float64Array of `nPhase` values for the phase of one axis: in the kernel's memory when it
 * runs (with room for the rate samples and `mCount` averaging factors and their sums), else a
 * plain array (one per length, reused). A view stays valid until a call on this thread with a
 * larger size (growing the memory detaches old views): take one per axis, right before using it.
 */
export function allanScratch(nPhase: number, mCount: number): Float64Array {
  const k = instance();
  if (!k) return plain?.length === nPhase ? plain : (plain = new Float64Array(nPhase));
  const need = layout(nPhase, mCount).end;
  const have = k.memory.buffer.byteLength;
  if (need > have) k.memory.grow(Math.ceil((need - have) / 65536));
  return new Float64Array(k.memory.buffer, 0, nPhase);
}

/** True when `x` is a phase view this thread's kernel handed out (allanScratch). */
function owned(k: KernelExports | null | undefined, x: Float64Array): k is KernelExports {
  return !!k && x.buffer === k.memory.buffer && x.byteOffset === 0;
}

/**
 * phaseFromRate (allan-deviation.ts) in the module, for an `out` that allanScratch handed out:
 * y copied in beside it, the same loops in the same order (same bits). False when the caller
 * must run the JS loops (x elsewhere, or y neither Float32Array nor Float64Array).
 */
export function wasmPhase(y: ArrayLike<number>, tau0S: number, out: Float64Array): boolean {
  const k = kernel;
  const n = y.length;
  if (!owned(k, out) || out.length < n + 1) return false;
  const { yAt } = layout(out.length, 0);
  if (y instanceof Float32Array) {
    new Float32Array(k.memory.buffer, yAt, n).set(y);
    k.phase32(yAt, n, tau0S, 0);
  } else if (y instanceof Float64Array) {
    new Float64Array(k.memory.buffer, yAt, n).set(y);
    k.phase64(yAt, n, tau0S, 0);
  } else return false;
  return true;
}

/**
 * overlappingSums (allan-deviation.ts) for a phase `x` that `allanScratch` handed out: true when
 * the WebAssembly kernel wrote the sums into `out`, false when the caller must run the JS kernel
 * (no WebAssembly here, x elsewhere, or no room for the ms). `progress` is called as the JS
 * kernel's onBlock is (every 8 blocks); an exception it throws (a cancel) ends the call.
 */
export function wasmOverlappingSums(
  x: Float64Array,
  nPhase: number,
  ms: readonly number[],
  out: Float64Array,
  progress?: (fraction: number) => void,
): boolean {
  const k = kernel; // only an instance that handed out x can own it
  if (!owned(k, x) || x.length < nPhase) return false;
  const { msAt, outAt, end } = layout(x.length, ms.length);
  if (end > k.memory.buffer.byteLength || end >= 2 ** 31) return false; // no room; offsets are i32 in the module
  if (ms.some((m) => !Number.isInteger(m) || m < 1 || 2 * m > nPhase - 1)) return false; // allanDeviation's usable m only
  new Int32Array(k.memory.buffer, msAt, ms.length).set(ms);
  onBlock = progress;
  try {
    k.overlappingSums(0, nPhase, msAt, ms.length, outAt);
  } finally {
    onBlock = undefined;
  }
  out.set(new Float64Array(k.memory.buffer, outAt, ms.length));
  return true;
}
