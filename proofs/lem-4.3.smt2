; cips-verify theorem lem-4.3
; paper: Lem 4.3; erratum: E9; form: corrected
; scope: 1-D, every closed interval, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.3 corrected (E9), 1-D, any modulus: if x = C(t_k) is in A but not in A (-) w(h) (h > 0), then
; the trajectory c equal to x up to t_k, then x - w(s - t_k) toward the violated end (capped at
; s - t_k = h), is admissible (|c(s2) - c(s1)| <= w(s2 - s1) for all s1 <= s2) and is outside A at
; t_k + h. With h = dt + L_reg: the robust region A (-) w(dt + L_reg) of E1 cannot be enlarged.
; Proof idea: |w(m2) - w(m1)| <= w(m2 - m1) <= w(s2 - s1) by subadditivity and monotonicity, where
; m = clamp(s - t_k, 0, h) moves no faster than s.
; Solver: A a closed interval with finite or infinite ends, w uninterpreted with w(0) = 0,
; monotonicity and subadditivity at the arguments used, s1, s2, t_k, h symbolic. unsat.
(set-logic QF_UFLRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun t_k () Real)
(declare-fun h () Real)
(declare-fun x () Real)
(declare-fun w (Real) Real)
(declare-fun s1 () Real)
(declare-fun s2 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (>= t_k 0.0))
(assert (> h 0.0))
(assert (and (=> has_lo (>= x lo)) (=> has_hi (<= x hi))))
(assert (let ((a!1 (=> has_lo (>= x (+ lo (w h)))))
      (a!2 (=> has_hi (<= x (- hi (w h))))))
  (not (and a!1 a!2))))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 h) (<= (w 0.0) (w h)))))
(assert (let ((a!1 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k)))))
  (and (= (w 0.0) 0.0) (=> (<= 0.0 a!1) (<= (w 0.0) (w a!1))))))
(assert (let ((a!1 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k))))
      (a!2 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k)))))
  (=> (and (>= a!1 0.0) (<= a!1 a!2)) (<= (w a!1) (w a!2)))))
(assert (let ((a!1 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k))))
      (a!2 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k)))))
(let ((a!3 (and (>= a!1 0.0) (>= (- a!2 a!1) 0.0) (= a!2 (+ a!1 (- a!2 a!1)))))
      (a!4 (<= (w a!2) (+ (w a!1) (w (- a!2 a!1))))))
  (=> a!3 a!4))))
(assert (let ((a!1 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k))))
      (a!2 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k)))))
  (=> (and (>= (- a!1 a!2) 0.0) (<= (- a!1 a!2) (- s2 s1)))
      (<= (w (- a!1 a!2)) (w (- s2 s1))))))
; negated conclusion
(assert (let ((a!1 (and has_lo (< x (+ lo (w h)))))
      (a!2 (ite (>= (- (+ t_k h) t_k) h) h (- (+ t_k h) t_k)))
      (a!6 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k))))
      (a!7 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k))))
      (a!10 (ite (<= t_k t_k) 0.0 (ite (>= (- t_k t_k) h) h (- t_k t_k)))))
(let ((a!3 (w (ite (<= (+ t_k h) t_k) 0.0 a!2)))
      (a!8 (- (ite a!1 (- x (w a!6)) (+ x (w a!6)))
              (ite a!1 (- x (w a!7)) (+ x (w a!7)))))
      (a!11 (distinct (ite a!1 (- x (w a!10)) (+ x (w a!10))) x)))
(let ((a!4 (=> has_lo (>= (ite a!1 (- x a!3) (+ x a!3)) lo)))
      (a!5 (=> has_hi (<= (ite a!1 (- x a!3) (+ x a!3)) hi)))
      (a!9 (and (>= s1 0.0)
                (<= s1 s2)
                (> (ite (>= a!8 0.0) a!8 (- a!8)) (w (- s2 s1))))))
  (or (and a!4 a!5) a!9 a!11)))))
(check-sat)
; expected answer: unsat
