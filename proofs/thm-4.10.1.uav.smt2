; cips-verify theorem thm-4.10.1.uav
; paper: Thm 4.10(1); erratum: E5; form: corrected
; scope: UAV instance (0.55 t + 0.95 sqrt(t), radius 1.5)
; expected: unsat: the statement is proved (its negation has no model)
;
; The UAV case with errors that add (E5): 0.55 t + 0.95 sqrt(t) <= 1.5 holds exactly for t <= 1, so the
; worst-case horizon of the sum is tau = 1 s (trigger at 1 - 0.35 = 0.65 s), not 900/361 s.
; Solver: sqrt(t) as q >= 0 with q^2 = t; nonlinear real arithmetic. unsat.
(set-logic QF_NRA)
(declare-fun t () Real)
(declare-fun sqrt_t () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= t 0.0))
(assert (and (>= sqrt_t 0.0) (= (* sqrt_t sqrt_t) t)))
; negated conclusion
(assert (distinct (>= (/ 3.0 2.0) (+ (* (/ 11.0 20.0) t) (* (/ 19.0 20.0) sqrt_t)))
          (<= t 1.0)))
(check-sat)
; expected answer: unsat
