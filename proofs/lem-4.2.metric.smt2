; cips-verify theorem lem-4.2.metric
; paper: Lem 4.2; erratum: E1; form: corrected
; scope: any metric space, any set (ball-membership step)
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.2 corrected (E1) in any metric space, for any set A: the ball-membership step. If C(t_k) is
; in A (-) r with r = w(dt + L_reg) and d(C(t_k), C(t)) <= w(t - t_k) for t in [t_k, t_k + dt + L_reg],
; then C(t) is in A.
; Solver: uninterpreted sort of points, uninterpreted distance and set; A (-) r is any predicate with
; the ball property (used at the one point C(t)). unsat: holds in every dimension and every norm.
(set-logic QF_UFLRA)
(declare-sort Point 0)
(declare-fun dt () Real)
(declare-fun L_reg () Real)
(declare-fun eroded (Point Real) Bool)
(declare-fun w (Real) Real)
(declare-fun c (Real) Point)
(declare-fun t_k () Real)
(declare-fun t () Real)
(declare-fun d (Point Point) Real)
(declare-fun inA (Point) Bool)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (> dt 0.0))
(assert (>= L_reg 0.0))
(assert (eroded (c t_k) (w (+ dt L_reg))))
(assert (<= t_k t))
(assert (<= t (+ t_k dt L_reg)))
(assert (=> (<= t_k t) (<= (d (c t_k) (c t)) (w (- t t_k)))))
(assert (=> (and (>= (- t t_k) 0.0) (<= (- t t_k) (+ dt L_reg)))
    (<= (w (- t t_k)) (w (+ dt L_reg)))))
(assert (let ((a!1 (and (eroded (c t_k) (w (+ dt L_reg)))
                (<= (d (c t_k) (c t)) (w (+ dt L_reg))))))
  (=> a!1 (inA (c t)))))
; negated conclusion
(assert (not (inA (c t))))
(check-sat)
; expected answer: unsat
