; cips-verify theorem lem-4.4.published
; paper: Lem 4.4; erratum: E10; form: published
; scope: 1-D instance (A = [3, inf), L = 1, Delta t = 0)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Lem 4.4 with Def 4.1 as published (dominance in dist(x, A^c)): false for Delta t = 0 (E10).
; dist(x, A^c) is 0 on the whole complement, so a surrogate resting on the boundary "dominates" a
; true certificate that is outside A: the surrogate never leaves A_0 = A (tau_surr = inf) while the
; true certificate does.
; Solver: A = [3, inf), L = 1, Delta t = 0; c L-Lipschitz from c(0) in A; dominance at both time
; points used (for a constant u on the boundary it then holds at every time). Witness selection: u
; constant, c starts on the boundary and leaves at the maximal rate, t = 1. sat: u = 3, c(0) = 3,
; c(1) = 2.
(set-logic QF_UFLRA)
(declare-fun t () Real)
(declare-fun c (Real) Real)
(declare-fun u (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (> t 0.0))
(assert (<= 3.0 (c 0.0)))
(assert (let ((a!1 (ite (>= (- (c t) (c 0.0)) 0.0)
                (- (c t) (c 0.0))
                (- (- (c t) (c 0.0))))))
  (<= a!1 (* 1.0 t))))
(assert (<= 3.0 (u 0.0)))
(assert (<= 3.0 (u t)))
(assert (let ((a!1 (ite (>= 0.0 (- (u 0.0) 3.0)) 0.0 (- (u 0.0) 3.0)))
      (a!2 (ite (>= 0.0 (- (c 0.0) 3.0)) 0.0 (- (c 0.0) 3.0))))
  (<= a!1 a!2)))
(assert (let ((a!1 (ite (>= 0.0 (- (u t) 3.0)) 0.0 (- (u t) 3.0)))
      (a!2 (ite (>= 0.0 (- (c t) 3.0)) 0.0 (- (c t) 3.0))))
  (<= a!1 a!2)))
; negated conclusion
(assert (not (<= 3.0 (c t))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (u t) (u 0.0)))
(assert (= t 1.0))
(assert (= 3.0 (c 0.0)))
(assert (= (c t) (- (c 0.0) (* 1.0 t))))
(check-sat)
; expected answer: sat
