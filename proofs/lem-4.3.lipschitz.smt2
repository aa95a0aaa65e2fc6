; cips-verify theorem lem-4.3.lipschitz
; paper: Lem 4.3; erratum: E9; form: corrected
; scope: 1-D, every closed interval, Lipschitz, any history
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.3 corrected (E9) exactly as correction E9 states it, 1-D, Lipschitz: after ANY L-Lipschitz history
; p on [0, t_k], if x = p(t_k) is not in A (-) L h, the continuation x - L min(s - t_k, h) (toward the
; violated end) keeps the whole trajectory L-Lipschitz and leaves A by t_k + h.
; Proof idea: across t_k, |c(s2) - p(s1)| <= L (s2 - t_k) + L (t_k - s1) = L (s2 - s1): linear bounds
; add up exactly. (They do not for a concave modulus: lem-4.3.history-sqrt.)
; Solver: A a closed interval, L > 0, p uninterpreted with its Lipschitz bound at the pairs used.
; unsat (nonlinear: L times the times).
(set-logic QF_UFNRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun L () Real)
(declare-fun t_k () Real)
(declare-fun h () Real)
(declare-fun p (Real) Real)
(declare-fun s1 () Real)
(declare-fun s2 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (> L 0.0))
(assert (>= t_k 0.0))
(assert (> h 0.0))
(assert (and (=> has_lo (>= (p t_k) lo)) (=> has_hi (<= (p t_k) hi))))
(assert (let ((a!1 (=> has_lo (>= (p t_k) (+ lo (* L h)))))
      (a!2 (=> has_hi (<= (p t_k) (- hi (* L h))))))
  (not (and a!1 a!2))))
(assert (let ((a!1 (ite (>= (- (p s2) (p s1)) 0.0)
                (- (p s2) (p s1))
                (- (- (p s2) (p s1))))))
  (=> (and (>= s1 0.0) (<= s1 s2) (<= s2 t_k)) (<= a!1 (* L (- s2 s1))))))
(assert (let ((a!1 (ite (>= (- (p t_k) (p s1)) 0.0)
                (- (p t_k) (p s1))
                (- (- (p t_k) (p s1))))))
  (=> (and (>= s1 0.0) (<= s1 t_k)) (<= a!1 (* L (- t_k s1))))))
; negated conclusion
(assert (let ((a!1 (and has_lo (< (p t_k) (+ lo (* L h)))))
      (a!2 (ite (>= (- (+ t_k h) t_k) h) h (- (+ t_k h) t_k)))
      (a!5 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k))))
      (a!7 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k)))))
(let ((a!3 (* L (ite (<= (+ t_k h) t_k) 0.0 a!2)))
      (a!6 (ite (<= s2 t_k)
                (p s2)
                (ite a!1 (- (p t_k) (* L a!5)) (+ (p t_k) (* L a!5)))))
      (a!8 (ite (<= s1 t_k)
                (p s1)
                (ite a!1 (- (p t_k) (* L a!7)) (+ (p t_k) (* L a!7))))))
(let ((a!4 (ite (<= (+ t_k h) t_k)
                (p (+ t_k h))
                (ite a!1 (- (p t_k) a!3) (+ (p t_k) a!3))))
      (a!9 (> (ite (>= (- a!6 a!8) 0.0) (- a!6 a!8) (- (- a!6 a!8)))
              (* L (- s2 s1)))))
  (or (and (=> has_lo (>= a!4 lo)) (=> has_hi (<= a!4 hi)))
      (and (>= s1 0.0) (<= s1 s2) a!9))))))
(check-sat)
; expected answer: unsat
