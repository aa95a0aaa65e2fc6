; cips-verify theorem lem-4.4
; paper: Lem 4.4; erratum: E10; form: corrected
; scope: 1-D, every closed interval with a boundary, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.4 corrected (E10), 1-D, any modulus: if sd(u(t_k)) <= sd(c(t_k)) (sd the signed distance to
; the boundary of A) and u(t_k) is in A (-) w(dt), then c(t_k) is in A (-) w(dt) and c(t) is in A for
; t in [t_k, t_k + dt]. Applied to every sample before tau_surr: tau_surr <= tau_dt and c stays in A on
; [0, tau_surr], so a regeneration that completes by tau_surr is safe.
; Proof idea: in a normed space A (-) r = {sd >= r} for r >= 0, so dominance carries membership from
; u to c; then Lem 4.2.
; Solver: A a closed interval with at least one finite end (sd = min(x - lo, hi - x) over the finite
; ends), u and c uninterpreted, w an uninterpreted modulus, dt >= 0 (Delta t = 0 included). The
; universal "every sample before tau_surr" is used at the one sample t_k <= t. unsat.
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
  (<= a!2 a!4))))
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
