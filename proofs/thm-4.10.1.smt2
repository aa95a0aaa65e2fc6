; cips-verify theorem thm-4.10.1
; paper: Thm 4.10(1); erratum: E5; form: corrected
; scope: any metric space, any sets
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.10(1) corrected (E5, E7), any metric space, any sets A1, A2: (a) (A1 n A2) (-) r =
; (A1 (-) r) n (A2 (-) r) in the ball form, and (A1 (-) r) u (A2 (-) r) is inside (A1 u A2) (-) r;
; (b) the first exit time from A1 n A2 is min(tau_1, tau_2), finite or infinite. With (a), the sampled
; robust region of the composite is the intersection of the robust regions (each eroded with its own
; drift bound), so (b) applies to sampled horizons too.
; Proof idea: (a) a ball lies in an intersection iff it lies in both; (b) the exit set of A1 n A2 is
; the union of the exit sets, and the infimum of a union is the min of the infima.
; Solver: uninterpreted points, distance, sets, trajectory; the ball universals instantiated at the
; Skolem points of their negations; the infima by their lower-bound and approximation properties
; with flags for infinite horizons. unsat.
(set-logic QF_UFLRA)
(declare-sort Point 0)
(declare-fun r () Real)
(declare-fun tau_1 () Real)
(declare-fun finite_1 () Bool)
(declare-fun inA1 (Point) Bool)
(declare-fun c (Real) Point)
(declare-fun exit_1 (Real) Real)
(declare-fun eps () Real)
(declare-fun t0 () Real)
(declare-fun tau_2 () Real)
(declare-fun finite_2 () Bool)
(declare-fun inA2 (Point) Bool)
(declare-fun exit_2 (Real) Real)
(declare-fun y3 () Point)
(declare-fun d (Point Point) Real)
(declare-fun x () Point)
(declare-fun y2 () Point)
(declare-fun y1 () Point)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= r 0.0))
(assert (=> finite_1 (>= tau_1 0.0)))
(assert (let ((a!1 (not (inA1 (c (exit_1 eps))))))
  (=> (and finite_1 (> eps 0.0))
      (and (<= tau_1 (exit_1 eps)) (< (exit_1 eps) (+ tau_1 eps)) a!1))))
(assert (let ((a!1 (not (not (inA1 (c t0))))))
  (=> (and (>= t0 0.0) (or (not finite_1) (< t0 tau_1))) a!1)))
(assert (=> finite_2 (>= tau_2 0.0)))
(assert (let ((a!1 (not (inA2 (c (exit_2 eps))))))
  (=> (and finite_2 (> eps 0.0))
      (and (<= tau_2 (exit_2 eps)) (< (exit_2 eps) (+ tau_2 eps)) a!1))))
(assert (let ((a!1 (not (not (inA2 (c t0))))))
  (=> (and (>= t0 0.0) (or (not finite_2) (< t0 tau_2))) a!1)))
; negated conclusion
(assert (let ((a!1 (or (and (<= (d x y1) r) (not (inA1 y1)))
               (and (<= (d x y2) r) (not (inA2 y2)))))
      (a!3 (and (=> (<= (d x y3) r) (inA1 y3))
                (=> (<= (d x y3) r) (inA2 y3))
                (<= (d x y3) r)
                (not (and (inA1 y3) (inA2 y3)))))
      (a!4 (or (=> (<= (d x y3) r) (inA1 y3)) (=> (<= (d x y3) r) (inA2 y3))))
      (a!6 (ite (and finite_1 (or (not finite_2) (<= tau_1 tau_2))) tau_1 tau_2))
      (a!7 (not (and (inA1 (c t0)) (inA2 (c t0)))))
      (a!9 (ite (and finite_1 (or (not finite_2) (<= tau_1 tau_2)))
                (exit_1 eps)
                (exit_2 eps))))
(let ((a!2 (and (=> (<= (d x y1) r) (and (inA1 y1) (inA2 y1)))
                (=> (<= (d x y2) r) (and (inA1 y2) (inA2 y2)))
                a!1))
      (a!5 (and a!4 (<= (d x y3) r) (not (or (inA1 y3) (inA2 y3)))))
      (a!8 (and (>= t0 0.0) (or (not (or finite_1 finite_2)) (< t0 a!6)) a!7))
      (a!10 (=> (and (<= a!6 a!9) (< a!9 (+ a!6 eps)))
                (and (inA1 (c a!9)) (inA2 (c a!9))))))
  (or a!2 a!3 a!5 a!8 (and (or finite_1 finite_2) (> eps 0.0) a!10)))))
(check-sat)
; expected answer: unsat
