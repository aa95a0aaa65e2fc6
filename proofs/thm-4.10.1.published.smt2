; cips-verify theorem thm-4.10.1.published
; paper: Thm 4.10(1); erratum: E5; form: published
; scope: UAV instance (0.55 t, 0.95 sqrt(t), radius 1.5)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Thm 4.10(1) as applied in the UAV case: "tau_comp = min(tau_det, tau_stoch) = 900/361 s" for an error
; bounded by max(0.55 t, 0.95 sqrt(t)). False when bias and noise add (E5).
; The solver computes tau_det = 30/11, tau_stoch = 900/361 (from 0.55 tau = 1.5 and 0.95 sqrt(tau) =
; 1.5), the true horizon of the sum tau = 1 (0.55 tau + 0.95 sqrt(tau) = 1.5), and an error
; b + n with |b| <= 0.55 t, |n| <= 0.95 sqrt(t) that leaves the 1.5 m cylinder at t = 9/4 < 900/361.
; Witness selection: the violation time 9/4 (rational square root). sat.
(set-logic QF_NRA)
(declare-fun tau_det () Real)
(declare-fun tau_stoch () Real)
(declare-fun sqrt_tau_stoch () Real)
(declare-fun tau_sum () Real)
(declare-fun sqrt_tau_sum () Real)
(declare-fun t_violation () Real)
(declare-fun sqrt_t_violation () Real)
(declare-fun bias () Real)
(declare-fun noise () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (= (/ 3.0 2.0) (* (/ 11.0 20.0) tau_det)))
(assert (and (>= sqrt_tau_stoch 0.0) (= (* sqrt_tau_stoch sqrt_tau_stoch) tau_stoch)))
(assert (= (/ 3.0 2.0) (* (/ 19.0 20.0) sqrt_tau_stoch)))
(assert (and (>= sqrt_tau_sum 0.0) (= (* sqrt_tau_sum sqrt_tau_sum) tau_sum)))
(assert (= (/ 3.0 2.0) (+ (* (/ 11.0 20.0) tau_sum) (* (/ 19.0 20.0) sqrt_tau_sum))))
(assert (and (>= sqrt_t_violation 0.0)
     (= (* sqrt_t_violation sqrt_t_violation) t_violation)))
(assert (<= (ite (>= bias 0.0) bias (- bias)) (* (/ 11.0 20.0) t_violation)))
(assert (<= (ite (>= noise 0.0) noise (- noise)) (* (/ 19.0 20.0) sqrt_t_violation)))
; negated conclusion
(assert (let ((a!1 (< (/ 3.0 2.0)
              (ite (>= (+ bias noise) 0.0) (+ bias noise) (- (+ bias noise))))))
  (and (< tau_sum (ite (<= tau_det tau_stoch) tau_det tau_stoch))
       (>= t_violation 0.0)
       (<= t_violation (ite (<= tau_det tau_stoch) tau_det tau_stoch))
       a!1)))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (/ 9.0 4.0) t_violation))
(assert (= bias (* (/ 11.0 20.0) t_violation)))
(assert (= noise (* (/ 19.0 20.0) sqrt_t_violation)))
(check-sat)
; expected answer: sat
