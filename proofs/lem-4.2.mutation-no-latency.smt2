; cips-verify theorem lem-4.2.mutation-no-latency
; paper: Lem 4.2; erratum: E1; form: mutation
; scope: 1-D
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Mutation of lem-4.2: erode by w(dt) instead of w(dt + L_reg) (drop the latency term). Satisfiable:
; with L_reg > 0 a trajectory at the maximal rate leaves A between t_k + dt and the landing.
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
(assert (<= t (+ t_k dt L_reg)))
(assert (let ((a!1 (ite (>= (- (c t) (c t_k)) 0.0)
                (- (c t) (c t_k))
                (- (- (c t) (c t_k))))))
  (=> (<= t_k t) (<= a!1 (w (- t t_k))))))
(assert (=> (and (>= (- t t_k) 0.0) (<= (- t t_k) dt)) (<= (w (- t t_k)) (w dt))))
; negated conclusion
(assert (let ((a!1 (and (=> has_lo (>= (c t) lo)) (=> has_hi (<= (c t) hi)))))
  (not a!1)))
(check-sat)
; expected answer: sat
