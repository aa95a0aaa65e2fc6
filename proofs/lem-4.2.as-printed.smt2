; cips-verify theorem lem-4.2.as-printed
; paper: Lem 4.2; erratum: none; form: published
; scope: 1-D, every closed interval, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.2 as printed: if C(t_k) is in A (-) L dt then C(t) is in A for t in [t_k, t_k + dt]. True
; (here with a general modulus w in place of L h, 1-D, every closed interval).
; Solver: as lem-4.2 with radius w(dt) and window dt. unsat. The error of the paper is to apply it
; across the latency (lem-4.2.published, alg-2.published).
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
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 dt) (<= (w 0.0) (w dt)))))
(assert (let ((a!1 (=> has_lo (>= (c t_k) (+ lo (w dt)))))
      (a!2 (=> has_hi (<= (c t_k) (- hi (w dt))))))
  (and a!1 a!2)))
(assert (<= t_k t))
(assert (<= t (+ t_k dt)))
(assert (let ((a!1 (ite (>= (- (c t) (c t_k)) 0.0)
                (- (c t) (c t_k))
                (- (- (c t) (c t_k))))))
  (=> (<= t_k t) (<= a!1 (w (- t t_k))))))
(assert (=> (and (>= (- t t_k) 0.0) (<= (- t t_k) dt)) (<= (w (- t t_k)) (w dt))))
; negated conclusion
(assert (let ((a!1 (and (=> has_lo (>= (c t) lo)) (=> has_hi (<= (c t) hi)))))
  (not a!1)))
(check-sat)
; expected answer: unsat
