; cips-verify theorem lem-4.4.dist-complement-positive-radius
; paper: Lem 4.4; erratum: E10; form: corrected
; scope: 1-D, every closed interval with a boundary, any modulus with w(dt) > 0
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.4 with Def 4.1's dist(x, A^c) dominance is TRUE when the erosion radius is positive
; (w(dt) > 0): then dist(u, A^c) >= w(dt) > 0, so dist(c, A^c) > 0 puts c inside A, where dist(., A^c)
; is the signed distance. The published failure (lem-4.4.published) needs radius 0 (Delta t = 0 or a
; modulus that vanishes at dt); with latency the substantive error is lem-4.4.published-latency.
; Solver: as lem-4.4 with max(0, sd) in place of sd and w(dt) > 0. unsat.
(set-logic QF_UFLRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun dt () Real)
(declare-fun w (Real) Real)
(declare-fun t_k () Real)
(declare-fun t () Real)
(declare-fun u (Real) Real)
(declare-fun c (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (or has_lo has_hi))
(assert (>= dt 0.0))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 dt) (<= (w 0.0) (w dt)))))
(assert (> (w dt) 0.0))
(assert (>= t_k 0.0))
(assert (<= t_k t))
(assert (<= t (+ t_k dt)))
(assert (let ((a!1 (=> has_lo (>= (u t_k) (+ lo (w dt)))))
      (a!2 (=> has_hi (<= (u t_k) (- hi (w dt))))))
  (and a!1 a!2)))
(assert (let ((a!1 (ite (<= (- (u t_k) lo) (- hi (u t_k)))
                (- (u t_k) lo)
                (- hi (u t_k))))
      (a!3 (ite (<= (- (c t_k) lo) (- hi (c t_k)))
                (- (c t_k) lo)
                (- hi (c t_k)))))
(let ((a!2 (ite has_lo (ite has_hi a!1 (- (u t_k) lo)) (- hi (u t_k))))
      (a!4 (ite has_lo (ite has_hi a!3 (- (c t_k) lo)) (- hi (c t_k)))))
  (<= (ite (>= 0.0 a!2) 0.0 a!2) (ite (>= 0.0 a!4) 0.0 a!4)))))
(assert (let ((a!1 (ite (>= (- (c t) (c t_k)) 0.0)
                (- (c t) (c t_k))
                (- (- (c t) (c t_k))))))
  (=> (<= t_k t) (<= a!1 (w (- t t_k))))))
(assert (=> (and (>= (- t t_k) 0.0) (<= (- t t_k) dt)) (<= (w (- t t_k)) (w dt))))
; negated conclusion
(assert (let ((a!1 (=> has_lo (>= (c t_k) (+ lo (w dt)))))
      (a!2 (=> has_hi (<= (c t_k) (- hi (w dt)))))
      (a!3 (and (=> has_lo (>= (c t) lo)) (=> has_hi (<= (c t) hi)))))
  (or (not (and a!1 a!2)) (not a!3))))
(check-sat)
; expected answer: unsat
