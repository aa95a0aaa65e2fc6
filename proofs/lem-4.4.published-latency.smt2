; cips-verify theorem lem-4.4.published-latency
; paper: Lem 4.4; erratum: E10; form: published
; scope: 1-D instance (V2V: d_min = 3, L = 8.5, dt = 0.3, L_reg = 0.1)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Lem 4.4 published, with latency: "triggering R at or before tau_surr guarantees validity" is false
; when R takes L_reg to complete (E10: the regeneration must complete by tau_surr).
; Counterexample with the V2V numbers (surrogate = the true gap, radius L dt): samples 8.1, 5.55, 3.0
; at t = 0, 0.3, 0.6 so tau_surr = 0.6; triggered there, the regeneration lands at 0.7 with gap
; 2.15 < 3. Witness selection: the gap closes at the maximal rate, C(0.3) on the boundary 5.55. sat.
(set-logic QF_UFLRA)
(declare-fun c (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (> (c 0.0) (+ 3.0 (/ 51.0 20.0))))
(assert (>= (c 0.0) (+ 3.0 (/ 51.0 20.0))))
(assert (>= (c (/ 3.0 10.0)) (+ 3.0 (/ 51.0 20.0))))
(assert (not (>= (c (/ 3.0 5.0)) (+ 3.0 (/ 51.0 20.0)))))
(assert (let ((a!1 (ite (>= (- (c (/ 3.0 10.0)) (c 0.0)) 0.0)
                (- (c (/ 3.0 10.0)) (c 0.0))
                (- (- (c (/ 3.0 10.0)) (c 0.0))))))
  (>= (/ 51.0 20.0) a!1)))
(assert (let ((a!1 (ite (>= (- (c (/ 3.0 5.0)) (c 0.0)) 0.0)
                (- (c (/ 3.0 5.0)) (c 0.0))
                (- (- (c (/ 3.0 5.0)) (c 0.0))))))
  (>= (/ 51.0 10.0) a!1)))
(assert (let ((a!1 (ite (>= (- (c (/ 7.0 10.0)) (c 0.0)) 0.0)
                (- (c (/ 7.0 10.0)) (c 0.0))
                (- (- (c (/ 7.0 10.0)) (c 0.0))))))
  (>= (/ 119.0 20.0) a!1)))
(assert (let ((a!1 (ite (>= (- (c (/ 3.0 5.0)) (c (/ 3.0 10.0))) 0.0)
                (- (c (/ 3.0 5.0)) (c (/ 3.0 10.0)))
                (- (- (c (/ 3.0 5.0)) (c (/ 3.0 10.0)))))))
  (>= (/ 51.0 20.0) a!1)))
(assert (let ((a!1 (ite (>= (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0))) 0.0)
                (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0)))
                (- (- (c (/ 7.0 10.0)) (c (/ 3.0 10.0)))))))
  (>= (/ 17.0 5.0) a!1)))
(assert (let ((a!1 (ite (>= (- (c (/ 7.0 10.0)) (c (/ 3.0 5.0))) 0.0)
                (- (c (/ 7.0 10.0)) (c (/ 3.0 5.0)))
                (- (- (c (/ 7.0 10.0)) (c (/ 3.0 5.0)))))))
  (>= (/ 17.0 20.0) a!1)))
; negated conclusion
(assert (not (<= 3.0 (c (/ 7.0 10.0)))))
; witness selection (only shrinks the model set: the correction's counterexample)
(assert (= (/ 111.0 20.0) (c (/ 3.0 10.0))))
(assert (= (c (/ 3.0 10.0)) (- (c 0.0) (/ 51.0 20.0))))
(assert (= (c (/ 3.0 5.0)) (- (c (/ 3.0 10.0)) (/ 51.0 20.0))))
(assert (= (c (/ 7.0 10.0)) (- (c (/ 3.0 5.0)) (/ 17.0 20.0))))
(check-sat)
; expected answer: sat
