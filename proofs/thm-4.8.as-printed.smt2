; cips-verify theorem thm-4.8.as-printed
; paper: Thm 4.8; erratum: none; form: published
; scope: any certificate space (only the sample times matter)
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.8 as printed: with tau_dt the first sample where V = 0 and "maintaining V = 1" meaning every
; sample read on the old object (strictly before the regeneration lands: E2 reads after applying)
; has V = 1, the latest initiation is t_r = tau_dt - L_reg, and t_r >= 0 when L_reg <= tau_dt. True.
; Solver: V an uninterpreted predicate of the sample time, false at tau_dt and true before it. unsat.
; The paper's error lies elsewhere: a closed-loop engine learns tau_dt only at tau_dt (E1, alg-2).
(set-logic QF_UFLRA)
(declare-fun tau_dt () Real)
(declare-fun L_reg () Real)
(declare-fun V (Real) Bool)
(declare-fun s () Real)
(declare-fun t () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= tau_dt 0.0))
(assert (> L_reg 0.0))
(assert (<= L_reg tau_dt))
(assert (not (V tau_dt)))
(assert (=> (and (>= s 0.0) (< s tau_dt)) (V s)))
; negated conclusion
(assert (let ((a!1 (and (>= s 0.0) (< s (+ (- tau_dt L_reg) L_reg)) (not (V s))))
      (a!2 (and (> t (- tau_dt L_reg)) (not (< tau_dt (+ t L_reg))))))
  (or a!1 a!2 (< (- tau_dt L_reg) 0.0))))
(check-sat)
; expected answer: unsat
