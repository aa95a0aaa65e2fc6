; cips-verify theorem alg-2.v2v
; paper: Alg 2; erratum: E1; form: corrected
; scope: 1-D instance (V2V), every run
; expected: unsat: the statement is proved (its negation has no model)
;
; Alg 2 corrected at the V2V numbers (d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1): the robust boundary
; 3 + 8.5 (0.3 + 0.1) = 6.4 m is safe for every run (E1: "z3 finds no counterexample there").
; Solver: the invariant obligations of alg-2 with these numerals and the Lipschitz modulus 8.5 h.
; unsat.
(set-logic QF_UFLRA)
(declare-fun c_new (Real) Real)
(declare-fun land () Real)
(declare-fun now () Real)
(declare-fun pending () Bool)
(declare-fun t () Real)
(declare-fun p () Real)
(declare-fun c_cur (Real) Real)
(declare-fun land_0 () Real)
(declare-fun c_init (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> false (<= 3.0 0.0)))
(assert (let ((a!1 (>= (c_new land)
               (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0)))))))
  (=> (and pending (<= land (+ now (/ 3.0 10.0)))) a!1)))
(assert (let ((a!1 (>= (c_new land)
               (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0)))))))
  (=> (and pending (<= land t)) a!1)))
(assert (let ((a!1 (ite (>= (- (c_cur t) (c_cur p)) 0.0)
                (- (c_cur t) (c_cur p))
                (- (- (c_cur t) (c_cur p))))))
  (=> (<= p t) (<= a!1 (* (/ 17.0 2.0) (- t p))))))
(assert (let ((a!1 (ite (>= (- (c_new t) (c_new land)) 0.0)
                (- (c_new t) (c_new land))
                (- (- (c_new t) (c_new land))))))
  (=> (<= land t) (<= a!1 (* (/ 17.0 2.0) (- t land))))))
; negated conclusion
(assert (let ((a!1 (>= (c_init 0.0)
               (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0))))))
      (a!2 (=> false
               (and (<= 0.0 land_0)
                    (<= land_0 (+ 0.0 (/ 3.0 10.0) (/ 1.0 10.0))))))
      (a!4 (>= (c_cur p) (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0))))))
      (a!5 (=> pending
               (and (<= now land) (<= land (+ p (/ 3.0 10.0) (/ 1.0 10.0))))))
      (a!7 (ite (and pending (<= land (+ now (/ 3.0 10.0))))
                (c_new (+ now (/ 3.0 10.0)))
                (c_cur (+ now (/ 3.0 10.0)))))
      (a!9 (ite (and pending (<= land (+ now (/ 3.0 10.0)))) land p))
      (a!12 (not (and pending (<= land (+ now (/ 3.0 10.0))))))
      (a!19 (<= 3.0 (ite (and pending (<= land t)) (c_new t) (c_cur t)))))
(let ((a!3 (not (and a!1 (<= 0.0 0.0) (=> (not false) (= 0.0 0.0)) a!2)))
      (a!6 (and a!4 (<= p now) (=> (not pending) (= p now)) a!5))
      (a!8 (>= a!7 (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0)))))))
(let ((a!10 (ite (and pending (<= land (+ now (/ 3.0 10.0))))
                 (c_new (ite a!8 (+ now (/ 3.0 10.0)) a!9))
                 (c_cur (ite a!8 (+ now (/ 3.0 10.0)) a!9))))
      (a!13 (or (and pending a!12) (and (not a!8) (not (and pending a!12)))))
      (a!15 (ite (and (not a!8) (not (and pending a!12)))
                 (+ (+ now (/ 3.0 10.0)) (/ 1.0 10.0))
                 land)))
(let ((a!11 (>= a!10 (+ 3.0 (* (/ 17.0 2.0) (+ (/ 3.0 10.0) (/ 1.0 10.0))))))
      (a!14 (=> (not a!13)
                (= (ite a!8 (+ now (/ 3.0 10.0)) a!9) (+ now (/ 3.0 10.0)))))
      (a!16 (<= a!15
                (+ (ite a!8 (+ now (/ 3.0 10.0)) a!9) (/ 3.0 10.0) (/ 1.0 10.0)))))
(let ((a!17 (=> a!13 (and (<= (+ now (/ 3.0 10.0)) a!15) a!16))))
(let ((a!18 (and a!11
                 (<= (ite a!8 (+ now (/ 3.0 10.0)) a!9) (+ now (/ 3.0 10.0)))
                 a!14
                 a!17)))
  (or (and a!1 a!3)
      (and a!6 (not a!18))
      (and a!6 (<= now t) (<= t (+ now (/ 3.0 10.0))) (not a!19))))))))))
(check-sat)
; expected answer: unsat
