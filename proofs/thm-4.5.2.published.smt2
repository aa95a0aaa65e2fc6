; cips-verify theorem thm-4.5.2.published
; paper: Thm 4.5(2); erratum: E9; form: published
; scope: 1-D instance (A* = [3, inf), L = 1)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Thm 4.5(2) published: false (E9). C(t) = 4 + |t - 1| with A* = [3, inf), L = 1, and the safe action
; at t_pi = 2 (C >= 4 > 3 throughout): c_pi = C(2) = 5 and A_pi = [5, inf). C(0) = 5 lies on the boundary
; of A_pi and C decreases right after 0, so the first exit from A_pi is at 0, not at t_pi = 2.
; Solver: C at t = 0, 1, 2, L-Lipschitz (extended linearly), safe at those points (A* is an interval,
; so between them too); the negated claim: some t < t_pi with C(t) not in A_pi. Witness selection:
; minimum C(1) = 4 with the maximal slopes. sat: C(0) = 5, C(1) = 4, C(2) = 5.
(set-logic QF_UFLRA)
(declare-fun c (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (let ((a!1 (ite (>= (- (c 1.0) (c 0.0)) 0.0)
                (- (c 1.0) (c 0.0))
                (- (- (c 1.0) (c 0.0))))))
  (>= 1.0 a!1)))
(assert (let ((a!1 (ite (>= (- (c 2.0) (c 0.0)) 0.0)
                (- (c 2.0) (c 0.0))
                (- (- (c 2.0) (c 0.0))))))
  (>= 2.0 a!1)))
(assert (let ((a!1 (ite (>= (- (c 2.0) (c 1.0)) 0.0)
                (- (c 2.0) (c 1.0))
                (- (- (c 2.0) (c 1.0))))))
  (>= 1.0 a!1)))
(assert (<= 3.0 (c 0.0)))
(assert (<= 3.0 (c 1.0)))
(assert (<= 3.0 (c 2.0)))
; negated conclusion
(assert (or (< (- (c 0.0) 3.0) (- (c 2.0) 3.0)) (< (- (c 1.0) 3.0) (- (c 2.0) 3.0))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (c 1.0) 4.0))
(assert (= (c 0.0) (+ (c 1.0) 1.0)))
(assert (= (c 2.0) (+ (c 1.0) 1.0)))
(check-sat)
; expected answer: sat
