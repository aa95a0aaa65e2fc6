; cips-verify theorem thm-4.9.published
; paper: Thm 4.9; erratum: E11; form: published
; scope: instance (tau_0 = 2, T = 10, L_reg = 1/2)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Thm 4.9 published (greedy minimal for every post-reset horizon): false (E11).
; The solver finds a post-reset horizon h for which regenerating early pays: with tau_0 = 2, T = 10,
; L_reg = 1/2, a sequence of two regenerations covers [0, 10] while the greedy sequence's two
; regenerations expire before T, so greedy needs more. In every such model the expiry l + h(l) is not
; monotone (a later landing expires earlier: E11's condition fails). Realizability is asserted:
; landings after L_reg, h >= L_reg (E6), each request after the previous regeneration took effect.
; Correction E11 gives no numbers here, so no witness is selected; the tests re-check whatever model the
; solver returns with exact arithmetic.
(set-logic QF_UFLRA)
(declare-fun h (Real) Real)
(declare-fun alt_l1 () Real)
(declare-fun alt_l2 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (<= (/ 1.0 2.0) (h alt_l1)))
(assert (<= (/ 1.0 2.0) (h alt_l2)))
(assert (<= (/ 1.0 2.0) (h 2.0)))
(assert (<= (/ 1.0 2.0) (h (+ 2.0 (h 2.0)))))
(assert (<= (/ 1.0 2.0) alt_l1))
(assert (>= 2.0 alt_l1))
(assert (>= (- alt_l2 (/ 1.0 2.0)) alt_l1))
(assert (<= alt_l2 (+ alt_l1 (h alt_l1))))
(assert (<= 10.0 (+ alt_l2 (h alt_l2))))
; negated conclusion
(assert (let ((a!1 (+ (+ 2.0 (h 2.0)) (h (+ 2.0 (h 2.0))))))
  (> 10.0 a!1)))
(check-sat)
; expected answer: sat
