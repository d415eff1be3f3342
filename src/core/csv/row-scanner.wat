;; The plain data rows of the app's CSV (session-csv-parse.ts, fastDataLine) read in WebAssembly
;; (issue 18: the CLI's reader was its bottleneck). A row is seven numbers [-]digits[.digits]
;; separated by ',', then an optional empty step cell (',' when the header has `step`), then
;; '\n' or '\r\n'. Each number is mant / 10^frac with mant ≤ 2^53 and frac ≤ 22: both exact
;; doubles, one correctly rounded division, so the same bits as the JS fast path and Number()
;; (Clinger 1990, fast-number.ts). Anything else (a label, an exponent, 17 digits, a cell the JS
;; path refuses, time not increasing, a line not ended in the input) stops the scan at the start
;; of that line: the JS parser reads that line and calls again after it.
;; Memory (byte offsets set by row-scanner.ts): POW10 f64[23] at 0; the input bytes at `src`; the
;; seven columns f64[cap] each, one after the other, at `cols`.
(module
  (memory (export "memory") 1)
  (global $pos (mut i32) (i32.const 0))
  (global $lastT (mut f64) (f64.const 0))

  ;; where the last scan stopped (the first byte not consumed) and the time of its last row
  (func (export "stoppedAt") (result i32) (global.get $pos))
  (func (export "lastTime") (result f64) (global.get $lastT))

  ;; scanRows(src, start, end, hasStep, lastT, cols, cap, maxLine) → rows read
  (func (export "scanRows")
    (param $src i32) (param $start i32) (param $end i32) (param $hasStep i32) (param $t0 f64)
    (param $cols i32) (param $cap i32) (param $maxLine i32) (result i32)
    (local $p i32) (local $line i32) (local $rows i32) (local $c i32) (local $ch i32)
    (local $neg i32) (local $d0 i32) (local $mant i64) (local $frac i32) (local $v f64)
    (local $colBytes i32) (local $lastT f64)
    (local.set $p (i32.add (local.get $src) (local.get $start)))
    (local.set $end (i32.add (local.get $src) (local.get $end)))
    (local.set $colBytes (i32.shl (local.get $cap) (i32.const 3)))
    (local.set $lastT (local.get $t0))
    (block $stop
      (loop $row
        (br_if $stop (i32.ge_u (local.get $rows) (local.get $cap)))
        (local.set $line (local.get $p))
        (local.set $c (i32.const 0))
        (loop $cell
          ;; sign
          (local.set $neg (i32.const 0))
          (if (i32.and (i32.lt_u (local.get $p) (local.get $end)) (i32.eq (i32.load8_u (local.get $p)) (i32.const 45)))
            (then (local.set $neg (i32.const 1)) (local.set $p (i32.add (local.get $p) (i32.const 1)))))
          (local.set $d0 (local.get $p))
          (local.set $mant (i64.const 0))
          (local.set $frac (i32.const 0))
          ;; integer digits (mant stays ≤ 2^53 or the row goes to JS: no i64 overflow)
          (block $intDone
            (loop $int
              (br_if $intDone (i32.ge_u (local.get $p) (local.get $end)))
              (local.set $ch (i32.sub (i32.load8_u (local.get $p)) (i32.const 48)))
              (br_if $intDone (i32.gt_u (local.get $ch) (i32.const 9)))
              (br_if $stop (i64.gt_u (local.get $mant) (i64.const 9007199254740992)))
              (local.set $mant (i64.add (i64.mul (local.get $mant) (i64.const 10)) (i64.extend_i32_u (local.get $ch))))
              (local.set $p (i32.add (local.get $p) (i32.const 1)))
              (br $int)))
          (br_if $stop (i32.eq (local.get $p) (local.get $d0))) ;; no digit: the JS path says what it is
          ;; fraction digits
          (if (i32.and (i32.lt_u (local.get $p) (local.get $end)) (i32.eq (i32.load8_u (local.get $p)) (i32.const 46)))
            (then
              (local.set $p (i32.add (local.get $p) (i32.const 1)))
              (block $fracDone
                (loop $fr
                  (br_if $fracDone (i32.ge_u (local.get $p) (local.get $end)))
                  (local.set $ch (i32.sub (i32.load8_u (local.get $p)) (i32.const 48)))
                  (br_if $fracDone (i32.gt_u (local.get $ch) (i32.const 9)))
                  (br_if $stop (i64.gt_u (local.get $mant) (i64.const 9007199254740992)))
                  (local.set $mant (i64.add (i64.mul (local.get $mant) (i64.const 10)) (i64.extend_i32_u (local.get $ch))))
                  (local.set $frac (i32.add (local.get $frac) (i32.const 1)))
                  (local.set $p (i32.add (local.get $p) (i32.const 1)))
                  (br $fr)))))
          (br_if $stop (i64.gt_u (local.get $mant) (i64.const 9007199254740992)))
          (br_if $stop (i32.gt_u (local.get $frac) (i32.const 22)))
          ;; (neg ? −mant : mant) / 10^frac, as JS computes it (−0 for "-0")
          (local.set $v (f64.div (f64.convert_i64_u (local.get $mant)) (f64.load (i32.shl (local.get $frac) (i32.const 3)))))
          (if (local.get $neg) (then (local.set $v (f64.neg (local.get $v)))))
          ;; column c, row `rows` (a row given up later is not counted, so its cells do not matter)
          (f64.store (i32.add (i32.add (local.get $cols) (i32.mul (local.get $c) (local.get $colBytes))) (i32.shl (local.get $rows) (i32.const 3))) (local.get $v))
          (if (i32.lt_u (local.get $c) (i32.const 6))
            (then
              (br_if $stop (i32.ge_u (local.get $p) (local.get $end)))
              (br_if $stop (i32.ne (i32.load8_u (local.get $p)) (i32.const 44)))
              (local.set $p (i32.add (local.get $p) (i32.const 1)))
              (local.set $c (i32.add (local.get $c) (i32.const 1)))
              (br $cell))))
        ;; an empty step cell, then the line's end
        (br_if $stop (i32.ge_u (local.get $p) (local.get $end)))
        (if (i32.eq (i32.load8_u (local.get $p)) (i32.const 44))
          (then
            (br_if $stop (i32.eqz (local.get $hasStep)))
            (local.set $p (i32.add (local.get $p) (i32.const 1)))
            (br_if $stop (i32.ge_u (local.get $p) (local.get $end)))))
        (if (i32.eq (i32.load8_u (local.get $p)) (i32.const 13))
          (then
            (local.set $p (i32.add (local.get $p) (i32.const 1)))
            (br_if $stop (i32.ge_u (local.get $p) (local.get $end)))))
        (br_if $stop (i32.ne (i32.load8_u (local.get $p)) (i32.const 10)))
        (br_if $stop (i32.gt_u (i32.sub (local.get $p) (local.get $line)) (local.get $maxLine)))
        ;; time must increase (the JS path refuses it with the line number)
        (local.set $v (f64.load (i32.add (local.get $cols) (i32.shl (local.get $rows) (i32.const 3)))))
        (br_if $stop (i32.eqz (f64.gt (local.get $v) (local.get $lastT))))
        (local.set $lastT (local.get $v))
        (local.set $p (i32.add (local.get $p) (i32.const 1)))
        (local.set $rows (i32.add (local.get $rows) (i32.const 1)))
        (global.set $pos (i32.sub (local.get $p) (local.get $src)))
        (br $row)))
    (if (i32.eqz (local.get $rows)) (then (global.set $pos (local.get $start))))
    (global.set $lastT (local.get $lastT))
    (local.get $rows))
)
