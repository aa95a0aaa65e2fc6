; cips-verify theorem lem-4.2
; paper: Lem 4.2; erratum: E1; form: corrected
; scope: 1-D, every closed interval, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.2 corrected (E1), 1-D: if C(t_k) is in A (-) w(dt + L_reg), then C(t) is in A for all t in
; [t_k, t_k + dt + L_reg].
; Proof idea: |C(t) - C(t_k)| <= w(t - t_k) <= w(dt + L_reg) (w non-decreasing), so C(t) lies in the
; closed ball of radius w(dt + L_reg) around C(t_k), which is inside A.
; Solver: A a closed interval with finite or infinite ends (erosion in closed form, see def-3.2), w an
; uninterpreted modulus (w(0) = 0, non-decreasing at the two arguments used), C an uninterpreted
; trajectory, all parameters symbolic. unsat. Tight: lem-4.3 proves that a smaller radius admits a
; trajectory leaving A before the regeneration lands.
(set-logic QF_UFLRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun dt () Real)
(declare-fun L_reg () Real)
(declare-fun w (Real) Real)
(declare-fun c (Real) Real)
(declare-fun t_k () Real)
(declare-fun t () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (> dt 0.0))
(assert (>= L_reg 0.0))
(assert (let ((a!1 (=> (<= 0.0 (+ dt L_reg)) (<= (w 0.0) (w (+ dt L_reg))))))
  (and (= (w 0.0) 0.0) a!1)))
(assert (let ((a!1 (>= (c t_k) (+ lo (w (+ dt L_reg)))))
      (a!2 (<= (c t_k) (- hi (w (+ dt L_reg))))))
  (and (=> has_lo a!1) (=> has_hi a!2))))
(assert (<= t_k t))
(assert (<= t (+ t_k dt L_reg)))
(assert (let ((a!1 (ite (>= (- (c t) (c t_k)) 0.0)
                (- (c t) (c t_k))
                (- (- (c t) (c t_k))))))
  (=> (<= t_k t) (<= a!1 (w (- t t_k))))))
(assert (=> (and (>= (- t t_k) 0.0) (<= (- t t_k) (+ dt L_reg)))
    (<= (w (- t t_k)) (w (+ dt L_reg)))))
; negated conclusion
(assert (let ((a!1 (and (=> has_lo (>= (c t) lo)) (=> has_hi (<= (c t) hi)))))
  (not a!1)))
(check-sat)
; expected answer: unsat
