; cips-verify theorem lem-4.3.published
; paper: Lem 4.3; erratum: E9; form: published
; scope: 1-D instance (A = [3, inf), L = 8.5, dt = 0.3)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Lem 4.3 published ("no policy can safely defer R beyond tau_dt"): false (E9).
; Counterexample: the constant trajectory C = 4 with A = [3, inf), L = 8.5, dt = 0.3. C(0) = 4 is
; not in A (-) L dt = [5.55, inf), so tau_dt = 0, but C stays in A for ever (tau = inf): a policy
; that defers the regeneration to T = 1 (or for ever) is safe.
; Solver: C at t = 0 and t = T, L-Lipschitz, extended linearly between and constantly after T (A is
; an interval, so the segment stays in A). Witness selection: C(0) = 4, C constant. sat.
(set-logic QF_UFLRA)
(declare-fun c (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (let ((a!1 (ite (>= (- (c 1.0) (c 0.0)) 0.0)
                (- (c 1.0) (c 0.0))
                (- (- (c 1.0) (c 0.0))))))
  (>= (/ 17.0 2.0) a!1)))
; negated conclusion
(assert (and (not (>= (c 0.0) (+ 3.0 (/ 51.0 20.0)))) (<= 3.0 (c 0.0)) (<= 3.0 (c 1.0))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (c 0.0) 4.0))
(assert (= (c 1.0) (c 0.0)))
(check-sat)
; expected answer: sat
