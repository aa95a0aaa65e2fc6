; cips-verify theorem alg-2.v2v-next-tick.mutation-no-rounding
; paper: Alg 2; erratum: E1; form: mutation
; scope: 1-D instance (V2V, effect at the next tick)
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Mutation of alg-2.v2v-next-tick: keep the effect at the next tick but erode by L (dt + L_reg)
; (6.4 m) instead of L (dt + ceil(L_reg / dt) dt) (8.1 m). Satisfiable: E1's "8.1 m for Alg 2 as
; printed".
(set-logic ALL)
(declare-fun n () Int)
(declare-fun c_new (Real) Real)
(declare-fun land () Real)
(declare-fun pending () Bool)
(declare-fun p () Real)
(declare-fun t () Real)
(declare-fun c_cur (Real) Real)
(declare-fun k () Int)
(declare-fun c_init (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= n 0))
(assert (let ((a!1 (<= land (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!2 (c_new (* (to_real (+ n 1)) (/ 3.0 10.0)))))
  (=> (and pending a!1) (>= a!2 (+ 3.0 (/ 17.0 5.0))))))
(assert (let ((a!1 (ite (>= (- (c_cur t) (c_cur p)) 0.0)
                (- (c_cur t) (c_cur p))
                (- (- (c_cur t) (c_cur p))))))
  (=> (<= p t) (<= a!1 (* (/ 17.0 2.0) (- t p))))))
; negated conclusion
(assert (let ((a!1 (=> (not false) (= 0.0 (* (to_real 0) (/ 3.0 10.0)))))
      (a!2 (= 0.0 (+ (* (to_real 0) (/ 3.0 10.0)) (/ 1.0 10.0))))
      (a!5 (=> (not pending) (= p (* (to_real n) (/ 3.0 10.0)))))
      (a!6 (= land (+ (* (to_real k) (/ 3.0 10.0)) (/ 1.0 10.0))))
      (a!9 (<= land (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!10 (c_new (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!11 (c_cur (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!19 (+ (* (to_real (+ n 1)) (/ 3.0 10.0)) (/ 1.0 10.0)))
      (a!26 (<= t (+ (* (to_real n) (/ 3.0 10.0)) (/ 3.0 10.0)))))
(let ((a!3 (and (> 0.0 (* (to_real 0) (/ 3.0 10.0)))
                a!2
                (<= 0 0)
                (<= (* (to_real 0) (/ 3.0 10.0)) (+ 0.0 (/ 3.0 10.0)))))
      (a!7 (and (< (* (to_real n) (/ 3.0 10.0)) land)
                a!6
                (<= k n)
                (<= (* (to_real k) (/ 3.0 10.0)) (+ p (/ 3.0 10.0)))))
      (a!12 (>= (ite (and pending a!9) a!10 a!11) (+ 3.0 (/ 17.0 5.0))))
      (a!13 (ite (and pending a!9) (* (to_real (+ n 1)) (/ 3.0 10.0)) p))
      (a!16 (not (and pending (not (and pending a!9))))))
(let ((a!4 (and (>= (c_init 0.0) (+ 3.0 (/ 17.0 5.0)))
                (<= 0.0 (* (to_real 0) (/ 3.0 10.0)))
                a!1
                (=> false a!3)))
      (a!8 (and (>= (c_cur p) (+ 3.0 (/ 17.0 5.0)))
                (<= p (* (to_real n) (/ 3.0 10.0)))
                a!5
                (=> pending a!7)))
      (a!14 (ite a!12 (* (to_real (+ n 1)) (/ 3.0 10.0)) a!13))
      (a!17 (or (and pending (not (and pending a!9))) (and (not a!12) a!16)))
      (a!20 (< (* (to_real (+ n 1)) (/ 3.0 10.0))
               (ite (and (not a!12) a!16) a!19 land)))
      (a!21 (to_real (ite (and (not a!12) a!16) (+ n 1) k)))
      (a!23 (<= (ite (and (not a!12) a!16) (+ n 1) k) (+ n 1))))
(let ((a!15 (<= a!14 (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!18 (= a!14 (* (to_real (+ n 1)) (/ 3.0 10.0))))
      (a!22 (= (ite (and (not a!12) a!16) a!19 land)
               (+ (* a!21 (/ 3.0 10.0)) (/ 1.0 10.0))))
      (a!27 (and a!8
                 (<= (* (to_real n) (/ 3.0 10.0)) t)
                 a!26
                 (not (<= 3.0 (c_cur t))))))
(let ((a!24 (=> a!17
                (and a!20
                     a!22
                     a!23
                     (<= (* a!21 (/ 3.0 10.0)) (+ a!14 (/ 3.0 10.0)))))))
(let ((a!25 (and (>= (ite (and pending a!9) (c_new a!14) (c_cur a!14))
                     (+ 3.0 (/ 17.0 5.0)))
                 a!15
                 (=> (not a!17) a!18)
                 a!24)))
  (or (and (>= (c_init 0.0) (+ 3.0 (/ 17.0 5.0))) (not a!4))
      (and a!8 (not a!25))
      a!27))))))))
(check-sat)
; expected answer: sat
