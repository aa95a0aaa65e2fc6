; cips-verify theorem thm-4.10.2
; paper: Thm 4.10(2); erratum: E12; form: corrected
; scope: any metric spaces, any sets
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.10(2) corrected (E12), any metric spaces, any sets: (continuous) if C1(t) in A1 implies C2(t)
; in A2 at every t, then tau(I1) <= tau(I2); (sampled) if the implication holds between the robust
; regions, C1(t_k) in A1 (-) r1 implies C2(t_k) in A2 (-) r2 at every sample, then
; tau_dt(I1) <= tau_dt(I2).
; Proof idea: contrapositive at a (near-)first exit time of I2.
; Solver: uninterpreted points, sets and trajectories (the sampled ones indexed by an integer tick);
; the infima by their properties, the first sampled exit by its minimality. unsat.
(set-logic ALL)
(declare-sort Point2 0)
(declare-sort Point1 0)
(declare-fun tau_2 () Real)
(declare-fun finite_2 () Bool)
(declare-fun inA2 (Point2) Bool)
(declare-fun c2 (Real) Point2)
(declare-fun exit_2 (Real) Real)
(declare-fun tau_1 () Real)
(declare-fun finite_1 () Bool)
(declare-fun inA1 (Point1) Bool)
(declare-fun c1 (Real) Point1)
(declare-fun K1 () Int)
(declare-fun K2 () Int)
(declare-fun robust2 (Point2) Bool)
(declare-fun c2_tick (Int) Point2)
(declare-fun robust1 (Point1) Bool)
(declare-fun c1_tick (Int) Point1)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> finite_2 (>= tau_2 0.0)))
(assert (let ((a!1 (and finite_2 (> (ite finite_1 (- tau_1 tau_2) 1.0) 0.0)))
      (a!2 (<= tau_2 (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0))))
      (a!3 (< (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0))
              (+ tau_2 (ite finite_1 (- tau_1 tau_2) 1.0))))
      (a!4 (c2 (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0)))))
  (=> a!1 (and a!2 a!3 (not (inA2 a!4))))))
(assert (=> finite_1 (>= tau_1 0.0)))
(assert (let ((a!1 (>= (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0)) 0.0))
      (a!2 (< (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0)) tau_1))
      (a!3 (c1 (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0)))))
  (=> (and a!1 (or (not finite_1) a!2)) (not (not (inA1 a!3))))))
(assert (let ((a!1 (c1 (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0))))
      (a!2 (c2 (exit_2 (ite finite_1 (- tau_1 tau_2) 1.0)))))
  (=> (inA1 a!1) (inA2 a!2))))
(assert (>= K1 0))
(assert (>= K2 0))
(assert (not (robust2 (c2_tick K2))))
(assert (=> (< K2 K1) (robust1 (c1_tick K2))))
(assert (=> (robust1 (c1_tick K2)) (inA1 (c1_tick K2))))
(assert (=> (robust1 (c1_tick K2)) (robust2 (c2_tick K2))))
; negated conclusion
(assert (or (and finite_2 (or (not finite_1) (< tau_2 tau_1))) (< K2 K1)))
(check-sat)
; expected answer: unsat
