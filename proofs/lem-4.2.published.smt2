; cips-verify theorem lem-4.2.published
; paper: Lem 4.2; erratum: E1; form: published
; scope: 1-D instance (V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Lem 4.2 as the paper applies it (V2V case study: "remains within A* throughout the inter-sample
; interval prior to regeneration"): radius L dt, safety claimed until the regeneration takes effect at
; t_k + dt + L_reg. False (E1).
; Counterexample at the paper's parameters d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1: the sample
; C(0.3) = 5.55 is in A (-) L dt = [5.55, inf), and C(0.7) = 2.15 < 3 at the instant the
; regeneration lands. Witness selection: C(0.3) on the published robust boundary, the gap closing at
; the maximal rate L. sat.
(set-logic QF_UFLRA)
(declare-fun c (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= (c (/ 3.0 10.0)) (+ 3.0 (/ 51.0 20.0))))
(assert (let ((a!1 (ite (>= (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0))) 0.0)
                (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0)))
                (- (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0)))))))
  (>= (/ 17.0 5.0) a!1)))
; negated conclusion
(assert (not (<= 3.0 (c (/ 7.0 10.0)))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (/ 111.0 20.0) (c (/ 3.0 10.0))))
(assert (= (c (/ 7.0 10.0)) (- (c (/ 3.0 10.0)) (/ 17.0 5.0))))
(check-sat)
; expected answer: sat
