;; The overlapping Allan kernel of allan-deviation.ts (overlappingSums, blockPair, blockSum) in
;; WebAssembly with 128-bit SIMD (issue 18: ~2.5× the JS kernel's speed on this VM).
;; Same arithmetic in the same order, so the same bits: the JS kernel's four accumulators
;; s0..s3 are here two f64x2 lanes pairs (s0,s1) and (s2,s3); terms i ≡ j (mod 4) go to lane j
;; within each 8192-sample block; the tail of a range goes into s0; a block's sum is
;; (s0 + s1) + (s2 + s3). No fused multiply-add (plain f64x2.mul then f64x2.add), as in JS.
;; 2·x[i+m] is x[i+m] + x[i+m] in the SIMD loops: exact, so the same bits as JS's 2 * x, and V8
;; rebuilt the constant 2 in every pass of the loop (issue 18: ~8 % of the kernel, 2-core VM).
;; Memory: x = phase f64[nPhase], y = the rate (for the phase), ms = i32[count], out = f64[count],
;; byte offsets given by the caller (wasm-kernel.ts). Compiled by scripts/build-wasm.mjs into overlapping-sums-wasm.ts.
(module
  (import "env" "progress" (func $progress (param f64)))
  (memory (export "memory") 1)

  ;; Σ over i in [from, end] of (x[i+2m] − 2x[i+m] + x[i])², lanes (s0,s1),(s2,s3) resumed from a01/a23
  (func $blockSum (param $x i32) (param $end i32) (param $m i32) (param $from i32) (param $a01 v128) (param $a23 v128) (result f64)
    (local $i i32) (local $pm i32) (local $p2 i32) (local $d v128) (local $xm v128) (local $s f64) (local $ds f64) (local $two v128) (local $p i32)
    (local.set $two (f64x2.splat (f64.const 2)))
    (local.set $pm (i32.shl (local.get $m) (i32.const 3)))
    (local.set $p2 (i32.shl (local.get $m) (i32.const 4)))
    (local.set $i (local.get $from))
    (block $done
      (loop $groups
        (br_if $done (i32.gt_s (i32.add (local.get $i) (i32.const 3)) (local.get $end)))
        (local.set $p (i32.add (local.get $x) (i32.shl (local.get $i) (i32.const 3))))
        (local.set $d (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p2)))
                                            (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm)))
                                 (v128.load (local.get $p))))
        (local.set $a01 (f64x2.add (local.get $a01) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $p (i32.add (local.get $p) (i32.const 16)))
        (local.set $d (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p2)))
                                            (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm)))
                                 (v128.load (local.get $p))))
        (local.set $a23 (f64x2.add (local.get $a23) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $i (i32.add (local.get $i) (i32.const 4)))
        (br $groups)))
    (local.set $s (f64x2.extract_lane 0 (local.get $a01)))
    (block $tdone
      (loop $tail
        (br_if $tdone (i32.gt_s (local.get $i) (local.get $end)))
        (local.set $p (i32.add (local.get $x) (i32.shl (local.get $i) (i32.const 3))))
        (local.set $ds (f64.add (f64.sub (f64.load (i32.add (local.get $p) (local.get $p2)))
                                         (f64.mul (f64.const 2) (f64.load (i32.add (local.get $p) (local.get $pm)))))
                                (f64.load (local.get $p))))
        (local.set $s (f64.add (local.get $s) (f64.mul (local.get $ds) (local.get $ds))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $tail)))
    (f64.add (f64.add (local.get $s) (f64x2.extract_lane 1 (local.get $a01)))
             (f64.add (f64x2.extract_lane 0 (local.get $a23)) (f64x2.extract_lane 1 (local.get $a23)))))

  (func $min (param $a i32) (param $b i32) (result i32)
    (select (local.get $a) (local.get $b) (i32.lt_s (local.get $a) (local.get $b))))

  (func $addOut (param $out i32) (param $k i32) (param $v f64)
    (local $q i32)
    (local.set $q (i32.add (local.get $out) (i32.shl (local.get $k) (i32.const 3))))
    (f64.store (local.get $q) (f64.add (f64.load (local.get $q)) (local.get $v))))

  ;; sums for m and 2m over the block [c, c + 8192) in one pass (x[i], x[i+2m] shared); 8191 = BLOCK − 1
  ;; eight samples a pass, then four: each lane still takes its terms in order (the same bits)
  (func $blockPair (param $x i32) (param $nPhase i32) (param $m i32) (param $c i32) (param $out i32) (param $k i32)
    (local $endA i32) (local $endB i32) (local $i i32) (local $p i32) (local $pm i32) (local $p2 i32) (local $p4 i32)
    (local $a01 v128) (local $a23 v128) (local $b01 v128) (local $b23 v128) (local $two v128)
    (local $lo v128) (local $xm v128) (local $q v128) (local $d v128) (local $e v128)
    (local.set $endA (call $min (i32.add (local.get $c) (i32.const 8191)) (i32.sub (i32.sub (local.get $nPhase) (i32.const 1)) (i32.shl (local.get $m) (i32.const 1)))))
    (local.set $endB (call $min (i32.add (local.get $c) (i32.const 8191)) (i32.sub (i32.sub (local.get $nPhase) (i32.const 1)) (i32.shl (local.get $m) (i32.const 2)))))
    (if (i32.lt_s (local.get $endB) (local.get $c))
      (then
        (call $addOut (local.get $out) (local.get $k)
          (call $blockSum (local.get $x) (local.get $endA) (local.get $m) (local.get $c) (v128.const f64x2 0 0) (v128.const f64x2 0 0)))
        (return)))
    (local.set $two (f64x2.splat (f64.const 2)))
    (local.set $pm (i32.shl (local.get $m) (i32.const 3)))
    (local.set $p2 (i32.shl (local.get $m) (i32.const 4)))
    (local.set $p4 (i32.shl (local.get $m) (i32.const 5)))
    (local.set $i (local.get $c))
    (block $done8
      (loop $groups8
        (br_if $done8 (i32.gt_s (i32.add (local.get $i) (i32.const 7)) (local.get $endB)))
        (local.set $p (i32.add (local.get $x) (i32.shl (local.get $i) (i32.const 3))))
        ;; lanes j = 0, 1
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a01 (f64x2.add (local.get $a01) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b01 (f64x2.add (local.get $b01) (f64x2.mul (local.get $e) (local.get $e))))
        ;; lanes j = 2, 3
        (local.set $p (i32.add (local.get $p) (i32.const 16)))
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a23 (f64x2.add (local.get $a23) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b23 (f64x2.add (local.get $b23) (f64x2.mul (local.get $e) (local.get $e))))
        (local.set $i (i32.add (local.get $i) (i32.const 4)))
        (local.set $p (i32.add (local.get $x) (i32.shl (local.get $i) (i32.const 3))))
        ;; lanes j = 0, 1
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a01 (f64x2.add (local.get $a01) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b01 (f64x2.add (local.get $b01) (f64x2.mul (local.get $e) (local.get $e))))
        ;; lanes j = 2, 3
        (local.set $p (i32.add (local.get $p) (i32.const 16)))
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a23 (f64x2.add (local.get $a23) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b23 (f64x2.add (local.get $b23) (f64x2.mul (local.get $e) (local.get $e))))
        (local.set $i (i32.add (local.get $i) (i32.const 4)))
        (br $groups8)))
    (block $done
      (loop $groups
        (br_if $done (i32.gt_s (i32.add (local.get $i) (i32.const 3)) (local.get $endB)))
        (local.set $p (i32.add (local.get $x) (i32.shl (local.get $i) (i32.const 3))))
        ;; lanes j = 0, 1
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a01 (f64x2.add (local.get $a01) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b01 (f64x2.add (local.get $b01) (f64x2.mul (local.get $e) (local.get $e))))
        ;; lanes j = 2, 3
        (local.set $p (i32.add (local.get $p) (i32.const 16)))
        (local.set $lo (v128.load (local.get $p)))
        (local.set $q (v128.load (i32.add (local.get $p) (local.get $p2))))
        (local.set $d (f64x2.add (f64x2.sub (local.get $q) (f64x2.add (local.tee $xm (v128.load (i32.add (local.get $p) (local.get $pm)))) (local.get $xm))) (local.get $lo)))
        (local.set $e (f64x2.add (f64x2.sub (v128.load (i32.add (local.get $p) (local.get $p4))) (f64x2.add (local.get $q) (local.get $q))) (local.get $lo)))
        (local.set $a23 (f64x2.add (local.get $a23) (f64x2.mul (local.get $d) (local.get $d))))
        (local.set $b23 (f64x2.add (local.get $b23) (f64x2.mul (local.get $e) (local.get $e))))
        (local.set $i (i32.add (local.get $i) (i32.const 4)))
        (br $groups)))
    (call $addOut (local.get $out) (local.get $k)
      (call $blockSum (local.get $x) (local.get $endA) (local.get $m) (local.get $i) (local.get $a01) (local.get $a23)))
    (call $addOut (local.get $out) (i32.add (local.get $k) (i32.const 1))
      (call $blockSum (local.get $x) (local.get $endB) (i32.shl (local.get $m) (i32.const 1)) (local.get $i) (local.get $b01) (local.get $b23))))

  ;; overlappingSums(x, nPhase, ms, count, out): byte offsets into memory; ms i32[count], out f64[count]
  (func (export "overlappingSums") (param $x i32) (param $nPhase i32) (param $ms i32) (param $count i32) (param $out i32)
    (local $maxLast i32) (local $c i32) (local $b i32) (local $k i32) (local $m i32) (local $end i32)
    (memory.fill (local.get $out) (i32.const 0) (i32.shl (local.get $count) (i32.const 3)))
    (local.set $maxLast (i32.sub (i32.sub (local.get $nPhase) (i32.const 1))
      (i32.shl (select (i32.load (local.get $ms)) (i32.const 1) (local.get $count)) (i32.const 1))))
    (block $blocksDone
      (loop $blocks
        (br_if $blocksDone (i32.gt_s (local.get $c) (local.get $maxLast)))
        (local.set $k (i32.const 0))
        (block $msDone
          (loop $eachM
            (br_if $msDone (i32.ge_s (local.get $k) (local.get $count)))
            (local.set $m (i32.load (i32.add (local.get $ms) (i32.shl (local.get $k) (i32.const 2)))))
            (if (i32.and (i32.lt_s (i32.add (local.get $k) (i32.const 1)) (local.get $count))
                         (i32.eq (i32.load (i32.add (local.get $ms) (i32.shl (i32.add (local.get $k) (i32.const 1)) (i32.const 2))))
                                 (i32.shl (local.get $m) (i32.const 1))))
              (then
                (call $blockPair (local.get $x) (local.get $nPhase) (local.get $m) (local.get $c) (local.get $out) (local.get $k))
                (local.set $k (i32.add (local.get $k) (i32.const 2))))
              (else
                (local.set $end (call $min (i32.add (local.get $c) (i32.const 8191))
                  (i32.sub (i32.sub (local.get $nPhase) (i32.const 1)) (i32.shl (local.get $m) (i32.const 1)))))
                (if (i32.ge_s (local.get $end) (local.get $c))
                  (then (call $addOut (local.get $out) (local.get $k)
                    (call $blockSum (local.get $x) (local.get $end) (local.get $m) (local.get $c) (v128.const f64x2 0 0) (v128.const f64x2 0 0)))))
                (local.set $k (i32.add (local.get $k) (i32.const 1)))))
            (br $eachM)))
        (if (i32.eq (i32.and (local.get $b) (i32.const 7)) (i32.const 7)) ;; progress every 8 blocks, as the JS kernel
          (then (call $progress (f64.div (f64.convert_i32_s (local.get $c)) (f64.convert_i32_s (local.get $maxLast))))))
        (local.set $c (i32.add (local.get $c) (i32.const 8192)))
        (local.set $b (i32.add (local.get $b) (i32.const 1)))
        (br $blocks))))

;; phaseFromRate (allan-deviation.ts, cumulate32/cumulate64) for y at `y` into x, one function
;; per element type (a Float32 sample promoted to f64 exactly): the mean in one sequential sum, a
;; constant signal's mean its value (σ = 0 exactly), then x[0] = 0, x[k+1] = x[k] + (y[k] − mean)·τ0;
;; the same operations in the same order as the JS loops, so the same bits.
(func (export "phase32") (param $y i32) (param $n i32) (param $tau0 f64) (param $x i32)
  (local $k i32) (local $v f64) (local $y0 f64) (local $mean f64) (local $constant i32) (local $acc f64)
  (local $q v128) (local $a01 v128) (local $a23 v128) (local $ne v128) (local $y0v v128) (local $s0 f64)
  (local.set $constant (i32.const 1))
  (if (i32.gt_s (local.get $n) (i32.const 0))
    (then (local.set $y0 (f64.promote_f32 (f32.load (local.get $y))))))
  ;; Σy in four lanes (k mod 4: (s0,s1) and (s2,s3)), the tail into s0, then (s0 + s1) + (s2 + s3):
  ;; cumulate32's order in allan-deviation.ts
  (local.set $y0v (f32x4.splat (f32.demote_f64 (local.get $y0))))
  (block $done
    (loop $sum
      (br_if $done (i32.gt_s (i32.add (local.get $k) (i32.const 4)) (local.get $n)))
      (local.set $q (v128.load (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 2)))))
      (local.set $a01 (f64x2.add (local.get $a01) (f64x2.promote_low_f32x4 (local.get $q))))
      (local.set $a23 (f64x2.add (local.get $a23)
        (f64x2.promote_low_f32x4 (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $q) (local.get $q)))))
      (local.set $ne (v128.or (local.get $ne) (f32x4.ne (local.get $q) (local.get $y0v))))
      (local.set $k (i32.add (local.get $k) (i32.const 4)))
      (br $sum)))
  (if (v128.any_true (local.get $ne)) (then (local.set $constant (i32.const 0))))
  (local.set $s0 (f64x2.extract_lane 0 (local.get $a01)))
  (block $done1
    (loop $tail
      (br_if $done1 (i32.ge_s (local.get $k) (local.get $n)))
      (local.set $v (f64.promote_f32 (f32.load (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 2))))))
      (local.set $s0 (f64.add (local.get $s0) (local.get $v)))
      (if (f64.ne (local.get $v) (local.get $y0)) (then (local.set $constant (i32.const 0))))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br $tail)))
  (local.set $mean (f64.add (f64.add (local.get $s0) (f64x2.extract_lane 1 (local.get $a01)))
                            (f64.add (f64x2.extract_lane 0 (local.get $a23)) (f64x2.extract_lane 1 (local.get $a23)))))
  (local.set $mean
    (if (result f64) (i32.eqz (local.get $n)) (then (f64.const 0))
      (else (if (result f64) (local.get $constant) (then (local.get $y0))
        (else (f64.div (local.get $mean) (f64.convert_i32_s (local.get $n))))))))
  (f64.store (local.get $x) (f64.const 0))
  (local.set $k (i32.const 0))
  (block $done2
    (loop $cum
      (br_if $done2 (i32.ge_s (local.get $k) (local.get $n)))
      (local.set $acc (f64.add (local.get $acc) (f64.mul (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 2))))) (local.get $mean)) (local.get $tau0))))
      (f64.store (i32.add (local.get $x) (i32.shl (i32.add (local.get $k) (i32.const 1)) (i32.const 3))) (local.get $acc))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br $cum))))

(func (export "phase64") (param $y i32) (param $n i32) (param $tau0 f64) (param $x i32)
  (local $k i32) (local $v f64) (local $y0 f64) (local $mean f64) (local $constant i32) (local $acc f64)
  (local $q v128) (local $r v128) (local $a01 v128) (local $a23 v128) (local $ne v128) (local $y0v v128) (local $s0 f64) (local $p i32)
  (local.set $constant (i32.const 1))
  (if (i32.gt_s (local.get $n) (i32.const 0))
    (then (local.set $y0 (f64.load (local.get $y)))))
  ;; as phase32: four lanes, the tail into s0, (s0 + s1) + (s2 + s3) (cumulate64's order)
  (local.set $y0v (f64x2.splat (local.get $y0)))
  (block $done
    (loop $sum
      (br_if $done (i32.gt_s (i32.add (local.get $k) (i32.const 4)) (local.get $n)))
      (local.set $p (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 3))))
      (local.set $q (v128.load (local.get $p)))
      (local.set $r (v128.load offset=16 (local.get $p)))
      (local.set $a01 (f64x2.add (local.get $a01) (local.get $q)))
      (local.set $a23 (f64x2.add (local.get $a23) (local.get $r)))
      (local.set $ne (v128.or (local.get $ne) (v128.or (f64x2.ne (local.get $q) (local.get $y0v)) (f64x2.ne (local.get $r) (local.get $y0v)))))
      (local.set $k (i32.add (local.get $k) (i32.const 4)))
      (br $sum)))
  (if (v128.any_true (local.get $ne)) (then (local.set $constant (i32.const 0))))
  (local.set $s0 (f64x2.extract_lane 0 (local.get $a01)))
  (block $done1
    (loop $tail
      (br_if $done1 (i32.ge_s (local.get $k) (local.get $n)))
      (local.set $v (f64.load (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 3)))))
      (local.set $s0 (f64.add (local.get $s0) (local.get $v)))
      (if (f64.ne (local.get $v) (local.get $y0)) (then (local.set $constant (i32.const 0))))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br $tail)))
  (local.set $mean (f64.add (f64.add (local.get $s0) (f64x2.extract_lane 1 (local.get $a01)))
                            (f64.add (f64x2.extract_lane 0 (local.get $a23)) (f64x2.extract_lane 1 (local.get $a23)))))
  (local.set $mean
    (if (result f64) (i32.eqz (local.get $n)) (then (f64.const 0))
      (else (if (result f64) (local.get $constant) (then (local.get $y0))
        (else (f64.div (local.get $mean) (f64.convert_i32_s (local.get $n))))))))
  (f64.store (local.get $x) (f64.const 0))
  (local.set $k (i32.const 0))
  (block $done2
    (loop $cum
      (br_if $done2 (i32.ge_s (local.get $k) (local.get $n)))
      (local.set $acc (f64.add (local.get $acc) (f64.mul (f64.sub (f64.load (i32.add (local.get $y) (i32.shl (local.get $k) (i32.const 3)))) (local.get $mean)) (local.get $tau0))))
      (f64.store (i32.add (local.get $x) (i32.shl (i32.add (local.get $k) (i32.const 1)) (i32.const 3))) (local.get $acc))
      (local.set $k (i32.add (local.get $k) (i32.const 1)))
      (br $cum))))
)
