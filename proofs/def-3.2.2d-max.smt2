; cips-verify theorem def-3.2.2d-max
; paper: Def 3.2; erratum: E7; form: corrected
; scope: 2-D, max norm, every closed box
; expected: unsat: the statement is proved (its negation has no model)
;
; Def 3.2 in 2-D with the max norm: for a box A = I1 x I2 (each side a closed interval with finite or
; infinite ends) and r >= 0, the ball form of A (-) r equals the box shrunk by r on every finite side.
; Proof idea: the max-norm ball is the square [x1 - r, x1 + r] x [x2 - r, x2 + r]; its four edge
; midpoints decide membership.
; Solver: as in 1-D, with the ball instantiated at the four points x +- r e_i and Skolemised in the
; other direction. unsat.
(set-logic QF_LRA)
(declare-fun a1_hi () Real)
(declare-fun a1_lo () Real)
(declare-fun a1_has_hi () Bool)
(declare-fun a1_has_lo () Bool)
(declare-fun a2_hi () Real)
(declare-fun a2_lo () Real)
(declare-fun a2_has_hi () Bool)
(declare-fun a2_has_lo () Bool)
(declare-fun r () Real)
(declare-fun y2 () Real)
(declare-fun y1 () Real)
(declare-fun x2 () Real)
(declare-fun x1 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and a1_has_lo a1_has_hi) (<= a1_lo a1_hi)))
(assert (=> (and a2_has_lo a2_has_hi) (<= a2_lo a2_hi)))
(assert (>= r 0.0))
; negated conclusion
(assert (let ((a!1 (and (=> a1_has_lo (>= x1 a1_lo)) (=> a1_has_hi (<= x1 a1_hi))))
      (a!2 (and (=> a2_has_lo (>= x2 a2_lo)) (=> a2_has_hi (<= x2 a2_hi))))
      (a!3 (ite (>= (- (- x1 r) x1) 0.0) (- (- x1 r) x1) (- (- (- x1 r) x1))))
      (a!4 (ite (>= (- x2 x2) 0.0) (- x2 x2) (- (- x2 x2))))
      (a!7 (ite (>= (- (+ x1 r) x1) 0.0) (- (+ x1 r) x1) (- (- (+ x1 r) x1))))
      (a!10 (ite (>= (- x1 x1) 0.0) (- x1 x1) (- (- x1 x1))))
      (a!11 (ite (>= (- (- x2 r) x2) 0.0) (- (- x2 r) x2) (- (- (- x2 r) x2))))
      (a!14 (ite (>= (- (+ x2 r) x2) 0.0) (- (+ x2 r) x2) (- (- (+ x2 r) x2))))
      (a!18 (ite (>= (- y1 x1) 0.0) (- y1 x1) (- (- y1 x1))))
      (a!19 (ite (>= (- y2 x2) 0.0) (- y2 x2) (- (- y2 x2))))
      (a!20 (not (and (=> a1_has_lo (>= y1 a1_lo))
                      (=> a1_has_hi (<= y1 a1_hi))
                      (=> a2_has_lo (>= y2 a2_lo))
                      (=> a2_has_hi (<= y2 a2_hi))))))
(let ((a!5 (and (=> a1_has_lo (>= (- x1 r) a1_lo))
                (=> a1_has_hi (<= (- x1 r) a1_hi))
                a!2))
      (a!8 (and (=> a1_has_lo (>= (+ x1 r) a1_lo))
                (=> a1_has_hi (<= (+ x1 r) a1_hi))
                a!2))
      (a!12 (and a!1
                 (=> a2_has_lo (>= (- x2 r) a2_lo))
                 (=> a2_has_hi (<= (- x2 r) a2_hi))))
      (a!15 (and a!1
                 (=> a2_has_lo (>= (+ x2 r) a2_lo))
                 (=> a2_has_hi (<= (+ x2 r) a2_hi))))
      (a!17 (and (and a!1 a!2)
                 (=> a1_has_lo (>= x1 (+ a1_lo r)))
                 (=> a1_has_hi (<= x1 (- a1_hi r)))
                 (=> a2_has_lo (>= x2 (+ a2_lo r)))
                 (=> a2_has_hi (<= x2 (- a2_hi r)))))
      (a!21 (and (<= (ite (>= a!18 a!19) a!18 a!19) r) a!20)))
(let ((a!6 (=> (<= (ite (>= a!3 a!4) a!3 a!4) r) a!5))
      (a!9 (=> (<= (ite (>= a!7 a!4) a!7 a!4) r) a!8))
      (a!13 (=> (<= (ite (>= a!10 a!11) a!10 a!11) r) a!12))
      (a!16 (=> (<= (ite (>= a!10 a!14) a!10 a!14) r) a!15))
      (a!22 (and a!17 (or (not (and a!1 a!2)) a!21))))
  (or (and (and a!1 a!2) a!6 a!9 a!13 a!16 (not a!17)) a!22)))))
(check-sat)
; expected answer: unsat
