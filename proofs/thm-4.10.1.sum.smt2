; cips-verify theorem thm-4.10.1.sum
; paper: Thm 4.10(1); erratum: E5; form: corrected
; scope: 2-D, Euclidean norm (modulus of a sum)
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.10(1) for errors that add (E5): in R^2 with the Euclidean norm, if the bias b and the noise n
; have moduli w1 and w2 then e = b + n has modulus w1 + w2: |e(t) - e(s)| <= |b(t) - b(s)| +
; |n(t) - n(s)| <= w1(h) + w2(h) (the triangle inequality). So the composite constraint must be eroded
; by w1 + w2, not by max(w1, w2).
; Solver: norms as nonnegative roots of their squares; nonlinear real arithmetic. unsat.
(set-logic QF_NRA)
(declare-fun db2 () Real)
(declare-fun db1 () Real)
(declare-fun norm_db () Real)
(declare-fun dn2 () Real)
(declare-fun dn1 () Real)
(declare-fun norm_dn () Real)
(declare-fun norm_de () Real)
(declare-fun w1_h () Real)
(declare-fun w2_h () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (and (>= norm_db 0.0) (= (* norm_db norm_db) (+ (* db1 db1) (* db2 db2)))))
(assert (and (>= norm_dn 0.0) (= (* norm_dn norm_dn) (+ (* dn1 dn1) (* dn2 dn2)))))
(assert (let ((a!1 (= (* norm_de norm_de) (+ (^ (+ db1 dn1) 2.0) (^ (+ db2 dn2) 2.0)))))
  (and (>= norm_de 0.0) a!1)))
(assert (<= norm_db w1_h))
(assert (<= norm_dn w2_h))
; negated conclusion
(assert (> norm_de (+ w1_h w2_h)))
(check-sat)
; expected answer: unsat
