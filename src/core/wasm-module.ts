/** The few WebAssembly and base64 globals core uses (its tsconfig has no DOM lib; Node and browsers have them). */
interface Globals {
  WebAssembly?: {
    Module: new (bytes: Uint8Array) => object;
    Instance: new (module: object, imports: object) => { exports: unknown };
  };
  atob?: (base64: string) => string;
}

/**
 * A WebAssembly module of core (base64, from scripts/build-wasm.mjs) compiled and instantiated
 * synchronously (allowed for a module this small even on a main thread: Chrome ≤ 4 kB), or null
 * where there is no WebAssembly, no SIMD, or compiling is refused (a CSP): callers then run JS.
 */
export function instantiateCoreWasm<T>(base64: string, imports: object = {}): T | null {
  const { WebAssembly: wasm, atob } = globalThis as unknown as Globals;
  if (!wasm || !atob) return null;
  try {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    return new wasm.Instance(new wasm.Module(bytes), imports).exports as T;
  } catch {
    return null;
  }
}
