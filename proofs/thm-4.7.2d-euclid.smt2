; cips-verify theorem thm-4.7.2d-euclid
; paper: Thm 4.7; erratum: none; form: corrected
; scope: 2-D, Euclidean norm, every closed disc
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.7 in 2-D with the Euclidean norm, S a closed disc of radius R > 0: sd(x) = R - |x - p|;
; (a) negative exactly outside S, (b) 1-Lipschitz (the reverse triangle inequality
; | |a - p| - |b - p| | <= |a - b|), (c) positive in int(S).
; Solver: norms as n >= 0 with n^2 = sum of squares; nonlinear real arithmetic. unsat.
(set-logic QF_NRA)
(declare-fun R () Real)
(declare-fun norm_a_p () Real)
(declare-fun p2 () Real)
(declare-fun a2 () Real)
(declare-fun p1 () Real)
(declare-fun a1 () Real)
(declare-fun norm_b_p () Real)
(declare-fun b2 () Real)
(declare-fun b1 () Real)
(declare-fun norm_a_b () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (> R 0.0))
(assert (>= norm_a_p 0.0))
(assert (= (* norm_a_p norm_a_p) (+ (^ (- a1 p1) 2.0) (^ (- a2 p2) 2.0))))
(assert (>= norm_b_p 0.0))
(assert (= (* norm_b_p norm_b_p) (+ (^ (- b1 p1) 2.0) (^ (- b2 p2) 2.0))))
(assert (>= norm_a_b 0.0))
(assert (= (* norm_a_b norm_a_b) (+ (^ (- a1 b1) 2.0) (^ (- a2 b2) 2.0))))
; negated conclusion
(assert (let ((a!1 (ite (>= (- (- R norm_a_p) (- R norm_b_p)) 0.0)
                (- (- R norm_a_p) (- R norm_b_p))
                (- (- (- R norm_a_p) (- R norm_b_p))))))
  (or (distinct (< (- R norm_a_p) 0.0) (> norm_a_p R))
      (> a!1 norm_a_b)
      (and (< norm_a_p R) (<= (- R norm_a_p) 0.0)))))
(check-sat)
; expected answer: unsat
