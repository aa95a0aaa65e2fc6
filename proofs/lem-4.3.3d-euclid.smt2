; cips-verify theorem lem-4.3.3d-euclid
; paper: Lem 4.3; erratum: E9; form: corrected
; scope: 3-D, Euclidean norm, any set, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Lem 4.3 corrected (E9) in R^3 with the Euclidean norm, for ANY set A (no shape assumed): if x is in
; A but not in A (-) r with r = w(h), there is y with |y - x| <= r outside A (the negation of the ball
; form, Skolemised); the trajectory x + (y - x) w(clamp(s - t_k, 0, h)) / r is admissible and reaches y
; at t_k + h.
; Proof idea: |c(s2) - c(s1)| = |y - x| |w(m2) - w(m1)| / r <= w(m2) - w(m1) <= w(s2 - s1).
; Solver: A does not appear: once y (outside A) is chosen, the claim is that the trajectory starts at
; x, is admissible and reaches y. The modulus is represented by its values at the seven arguments
; used, related by the axiom instances; squared norms; nonlinear real arithmetic. unsat for n = 3.
; The proof is the same for every n and every norm (only homogeneity is used); the solver checks the
; fixed dimensions 2 and 3.
(set-logic QF_NRA)
(declare-fun t_k () Real)
(declare-fun h () Real)
(declare-fun R () Real)
(declare-fun x3 () Real)
(declare-fun y3 () Real)
(declare-fun x2 () Real)
(declare-fun y2 () Real)
(declare-fun x1 () Real)
(declare-fun y1 () Real)
(declare-fun Wstart () Real)
(declare-fun Wend () Real)
(declare-fun W1 () Real)
(declare-fun W2 () Real)
(declare-fun s2 () Real)
(declare-fun s1 () Real)
(declare-fun W12 () Real)
(declare-fun Ws () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= t_k 0.0))
(assert (> h 0.0))
(assert (<= (+ (* (- y1 x1) (- y1 x1)) (* (- y2 x2) (- y2 x2)) (* (- y3 x3) (- y3 x3)))
    (* R R)))
(assert (let ((a!1 (ite (<= t_k t_k) 0.0 (ite (>= (- t_k t_k) h) h (- t_k t_k)))))
  (=> (= a!1 0.0) (= Wstart 0.0))))
(assert (let ((a!1 (ite (>= (- (+ t_k h) t_k) h) h (- (+ t_k h) t_k))))
(let ((a!2 (= (ite (<= (+ t_k h) t_k) 0.0 a!1) h)))
  (=> a!2 (= Wend R)))))
(assert (>= R 0.0))
(assert (>= W1 0.0))
(assert (let ((a!1 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k))))
      (a!2 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k)))))
  (=> (<= a!1 a!2) (<= W1 W2))))
(assert (<= W2 (+ W1 W12)))
(assert (let ((a!1 (ite (<= s2 t_k) 0.0 (ite (>= (- s2 t_k) h) h (- s2 t_k))))
      (a!2 (ite (<= s1 t_k) 0.0 (ite (>= (- s1 t_k) h) h (- s1 t_k)))))
  (=> (<= (- a!1 a!2) (- s2 s1)) (<= W12 Ws))))
(assert (>= Ws 0.0))
; negated conclusion
(assert (let ((a!1 (+ x1 (* (- y1 x1) (ite (> R 0.0) (/ Wend R) 0.0))))
      (a!2 (+ x2 (* (- y2 x2) (ite (> R 0.0) (/ Wend R) 0.0))))
      (a!3 (+ x3 (* (- y3 x3) (ite (> R 0.0) (/ Wend R) 0.0))))
      (a!4 (+ x1 (* (- y1 x1) (ite (> R 0.0) (/ W2 R) 0.0))))
      (a!5 (+ x1 (* (- y1 x1) (ite (> R 0.0) (/ W1 R) 0.0))))
      (a!6 (+ x2 (* (- y2 x2) (ite (> R 0.0) (/ W2 R) 0.0))))
      (a!7 (+ x2 (* (- y2 x2) (ite (> R 0.0) (/ W1 R) 0.0))))
      (a!8 (+ x3 (* (- y3 x3) (ite (> R 0.0) (/ W2 R) 0.0))))
      (a!9 (+ x3 (* (- y3 x3) (ite (> R 0.0) (/ W1 R) 0.0))))
      (a!11 (+ x1 (* (- y1 x1) (ite (> R 0.0) (/ Wstart R) 0.0))))
      (a!12 (+ x2 (* (- y2 x2) (ite (> R 0.0) (/ Wstart R) 0.0))))
      (a!13 (+ x3 (* (- y3 x3) (ite (> R 0.0) (/ Wstart R) 0.0)))))
(let ((a!10 (> (+ (* (- a!4 a!5) (- a!4 a!5))
                  (* (- a!6 a!7) (- a!6 a!7))
                  (* (- a!8 a!9) (- a!8 a!9)))
               (* Ws Ws))))
  (or (distinct a!1 y1)
      (distinct a!2 y2)
      (distinct a!3 y3)
      (and (>= s1 0.0) (<= s1 s2) a!10)
      (distinct a!11 x1)
      (distinct a!12 x2)
      (distinct a!13 x3)))))
(check-sat)
; expected answer: unsat
