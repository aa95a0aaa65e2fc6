; cips-verify theorem lem-4.3.history-sqrt
; paper: Lem 4.3; erratum: E9; form: corrected
; scope: 1-D instance (A = [0, inf), w = sqrt, h = 1)
; expected: unsat: the statement is proved (its negation has no model)
;
; Limit of E9 for non-linear moduli (a finding, not among the corrections): with w(h) = sqrt(h), A = [0, inf),
; h = 1, the history p(s) = 0.9 + sqrt(1 - s) on [0, 1] is sqrt-admissible, x = p(1) = 0.9 is not in
; A (-) w(1) = [1, inf), and yet NO sqrt-admissible continuation leaves A within h: the bound against
; the past point p(0) = 1.9 alone forces c(1 + b) >= 1.9 - sqrt(1 + b) >= 1.9 - sqrt(2) > 0.
; So "some admissible continuation leaves A within dt" depends on the history unless w is linear;
; the region is still tight over histories (lem-4.3 uses a constant history).
; Solver: three universal claims (history admissible; no exit; x outside A (-) 1), negated and
; disjoined, square roots as q >= 0 with q^2 = argument. unsat (nonlinear real arithmetic).
(set-logic QF_NRA)
(declare-fun y () Real)
(declare-fun qb () Real)
(declare-fun b () Real)
(declare-fun q () Real)
(declare-fun a1 () Real)
(declare-fun a2 () Real)
(declare-fun s1 () Real)
(declare-fun s2 () Real)
; negated conclusion
(assert (let ((a!1 (> (ite (>= (- a2 a1) 0.0) (- a2 a1) (- (- a2 a1))) q))
      (a!2 (ite (>= (- y (+ (/ 9.0 10.0) 1.0)) 0.0)
                (- y (+ (/ 9.0 10.0) 1.0))
                (- (- y (+ (/ 9.0 10.0) 1.0)))))
      (a!3 (not (and (>= (/ 9.0 10.0) 0.0) (< (/ 9.0 10.0) (+ 0.0 1.0))))))
  (or (and (>= s1 0.0)
           (<= s1 s2)
           (<= s2 1.0)
           (>= a1 0.0)
           (= (* a1 a1) (- 1.0 s1))
           (>= a2 0.0)
           (= (* a2 a2) (- 1.0 s2))
           (>= q 0.0)
           (= (* q q) (- s2 s1))
           a!1)
      (and (> b 0.0)
           (<= b 1.0)
           (>= qb 0.0)
           (= (* qb qb) (+ 1.0 b))
           (<= a!2 qb)
           (> 0.0 y))
      a!3)))
(check-sat)
; expected answer: unsat
