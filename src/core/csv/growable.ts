/**
 * An append-only Float64 buffer that doubles its capacity (amortised O(1) push). It starts small
 * and grows by need: a ZIP of 2 000 three-row CSVs kept 4 × 4 096 doubles (128 kB) per sensor
 * of each (issue 17); doubling from 16 to 10 M samples is 20 copies, the same amortised cost.
 */
export class GrowableFloat64 {
  private buf: Float64Array;
  length = 0;

  constructor(initialCapacity = 16) {
    this.buf = new Float64Array(initialCapacity);
  }

  /** Doubles allocated (for tests of the memory a parse holds). */
  get capacity(): number {
    return this.buf.length;
  }

  push(v: number): void {
    if (this.length === this.buf.length) {
      const next = new Float64Array(Math.max(16, this.buf.length * 2));
      next.set(this.buf);
      this.buf = next;
    }
    this.buf[this.length++] = v;
  }

  get(i: number): number {
    return this.buf[i];
  }

  /** A right-sized copy of the contents. */
  toArray(): Float64Array {
    return this.buf.slice(0, this.length);
  }
}

/** The typed array of one column: Float64 (time, or channels at full precision) or Float32. */
export type GrowableColumn = Float64Array | Float32Array;
type ColumnCtor = Float64ArrayConstructor | Float32ArrayConstructor;

/**
 * Parallel typed columns that grow together: one capacity check per row instead of one per
 * value (the CSV hot loop appends ~10 M values for an 8-hour record). Each column is Float64
 * unless `float32From` says otherwise: columns at index >= float32From are Float32, so an import
 * fills its six channels in the precision storage keeps (4 bytes a value, not 8: an 8-h 100 Hz
 * file holds 92 MB of columns instead of 161 MB; issue 18), and a write rounds like
 * `Float32Array.from` of the double.
 */
export class GrowableColumns {
  cols: GrowableColumn[];
  length = 0;
  private readonly ctors: ColumnCtor[];

  constructor(readonly width: number, initialCapacity = 4096, float32From = width) {
    this.ctors = Array.from({ length: width }, (_, c) => (c >= float32From ? Float32Array : Float64Array));
    this.cols = this.ctors.map((C) => new C(initialCapacity));
  }

  /** Index of a new row to write into `cols[c][i]`. */
  nextRow(): number {
    if (this.length === this.cols[0].length) this.reserve(this.length * 2);
    return this.length++;
  }

  /**
   * Appends `rows` rows given as columns (`src[c]` holds column c), growing like nextRow does
   * (doubling: no copy per call). A Float32 column rounds them as its element writes do.
   */
  appendRows(src: readonly Float64Array[], rows: number): void {
    const end = this.length + rows;
    if (end > this.cols[0].length) this.reserve(Math.max(end, 2 * this.cols[0].length));
    for (let c = 0; c < this.width; c++) this.cols[c].set(src[c].subarray(0, rows), this.length);
    this.length = end;
  }

  /** Room for `rows` rows (a reader that knows the input size skips the doublings). */
  reserve(rows: number): void {
    if (rows <= this.cols[0].length) return;
    this.cols = this.cols.map((c, k) => {
      const next = new this.ctors[k](rows);
      next.set(c.subarray(0, this.length));
      return next;
    });
  }

  /**
   * The columns at their length: views when nearly full (a reserved capacity estimated from the
   * first rows, which are a little shorter: copying ~100 MB to save < 10 % of it is not worth
   * it), right-sized copies otherwise.
   */
  toArrays(): GrowableColumn[] {
    const full = this.length >= 0.9 * this.cols[0].length;
    return this.cols.map((c) => (full ? c.subarray(0, this.length) : c.slice(0, this.length)));
  }
}
