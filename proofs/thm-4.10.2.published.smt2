; cips-verify theorem thm-4.10.2.published
; paper: Thm 4.10(2); erratum: E12; form: published
; scope: 1-D instance (A = [0, inf), L = dt = 1)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Thm 4.10(2) published for sampled horizons with one shared L: false (E12).
; Counterexample: A1 = A2 = [0, inf), L = dt = 1, c1(s) = 10 - s, c2(s) = 1 - s/10. c1 >= 0 iff s <= 10
; iff c2 >= 0, so the dependence holds at every time (also tau = 10 for both); but with the shared
; erosion radius L dt = 1, tau_dt(I1) = 10 and tau_dt(I2) = 1.
; Solver: c1 linear with slope >= -L, c2 = kappa c1 with kappa > 0 (so the dependence holds at every
; time by construction), first sampled exits K1, K2 as integers (for a linear c the samples before K
; are in A (-) 1 iff the first and the last are). Witness selection: c1(0) = 10 with the maximal slope,
; c2(0) on the robust boundary. sat with K1 = 10, K2 = 1, kappa = 1/10.
(set-logic QF_NIRA)
(declare-fun kappa () Real)
(declare-fun c1_slope () Real)
(declare-fun K1 () Int)
(declare-fun c1_0 () Real)
(declare-fun K2 () Int)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (> kappa 0.0))
(assert (>= 1.0 (ite (>= c1_slope 0.0) c1_slope (- c1_slope))))
(assert (>= 1.0
    (ite (>= (* kappa c1_slope) 0.0) (* kappa c1_slope) (- (* kappa c1_slope)))))
(assert (let ((a!1 (* c1_slope (- (* (to_real K1) 1.0) 1.0)))
      (a!3 (+ c1_0 (* c1_slope (* (to_real K1) 1.0)))))
(let ((a!2 (and (>= (+ c1_0 (* c1_slope 0.0)) (+ 0.0 1.0))
                (>= (+ c1_0 a!1) (+ 0.0 1.0)))))
  (and (>= K1 0) (or (= K1 0) a!2) (not (>= a!3 (+ 0.0 1.0)))))))
(assert (let ((a!1 (>= (* kappa (+ c1_0 (* c1_slope 0.0))) (+ 0.0 1.0)))
      (a!2 (* c1_slope (- (* (to_real K2) 1.0) 1.0)))
      (a!4 (+ c1_0 (* c1_slope (* (to_real K2) 1.0)))))
(let ((a!3 (and a!1 (>= (* kappa (+ c1_0 a!2)) (+ 0.0 1.0)))))
  (and (>= K2 0) (or (= K2 0) a!3) (not (>= (* kappa a!4) (+ 0.0 1.0)))))))
; negated conclusion
(assert (> K1 K2))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= c1_0 10.0))
(assert (= c1_slope (- 1.0)))
(assert (= 1.0 (* kappa (+ c1_0 (* c1_slope 0.0)))))
(check-sat)
; expected answer: sat
