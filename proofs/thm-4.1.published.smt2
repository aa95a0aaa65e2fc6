; cips-verify theorem thm-4.1.published
; paper: Thm 4.1; erratum: E8; form: published
; scope: 1-D instance (A = [3, inf), L = 1)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Thm 4.1 published, the Delta t -> 0 argument (tau_dt tends to tau): false (E8).
; Counterexample found by the solver: C(t) = 3 + |t - 1|, L = 1, A = [3, inf). C never leaves A
; (tau = inf), but for every dt = 1/m the sample at t = 1 is 3 < 3 + L dt, outside A (-) L dt, so
; tau_dt <= 1 (in fact = 1) for all m: tau_dt does not tend to tau.
; Solver: C piecewise linear with a kink at t = 1 (values c0 = C(0), c1 = C(1), slope m2 after 1),
; L-Lipschitz; "never leaves A" is exact for such a C (c0, c1 >= 3, m2 >= 0); the claim about every m
; is a universally quantified formula over the integers, checked by z3. Witness selection: C touches
; the boundary at t = 1 with the maximal slopes. sat with c0 = 4, c1 = 3, m2 = 1.
(set-logic ALL)
(declare-fun c0 () Real)
(declare-fun c1 () Real)
(declare-fun m2 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= 1.0 (ite (>= (- c1 c0) 0.0) (- c1 c0) (- (- c1 c0)))))
(assert (>= 1.0 (ite (>= m2 0.0) m2 (- m2))))
(assert (<= 3.0 c0))
(assert (<= 3.0 c1))
(assert (>= m2 0.0))
; negated conclusion
(assert (forall ((m Int))
  (let ((a!1 (< (* (to_real m) c1) (+ (* (to_real m) 3.0) 1.0))))
    (=> (>= m 1) a!1))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= 3.0 c1))
(assert (= c0 (+ c1 1.0)))
(assert (= 1.0 m2))
(check-sat)
; expected answer: sat
