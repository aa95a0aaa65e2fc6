; cips-verify theorem def-3.2
; paper: Def 3.2; erratum: E7; form: corrected
; scope: 1-D, every closed interval
; expected: unsat: the statement is proved (its negation has no model)
;
; Def 3.2 in 1-D: for a closed interval A (finite or infinite ends) and r >= 0, x is in the ball form
; {x in A : [x - r, x + r] inside A} iff it satisfies the closed form (x >= lo + r if lo is finite,
; x <= hi - r if hi is finite).
; Proof idea: ball form -> closed form by looking at the two ball points x - r and x + r; closed form
; -> ball form because every y with |y - x| <= r then lies between the ends.
; Solver: the negation is split into both directions; the universally quantified ball is
; instantiated at x - r and x + r in one direction and Skolemised (a point y of the ball outside A)
; in the other. unsat, for every interval and every r >= 0.
(set-logic QF_LRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun r () Real)
(declare-fun y () Real)
(declare-fun x () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (>= r 0.0))
; negated conclusion
(assert (let ((a!1 (and (=> has_lo (>= x lo)) (=> has_hi (<= x hi))))
      (a!2 (ite (>= (- (- x r) x) 0.0) (- (- x r) x) (- (- (- x r) x))))
      (a!3 (and (=> has_lo (>= (- x r) lo)) (=> has_hi (<= (- x r) hi))))
      (a!4 (ite (>= (- (+ x r) x) 0.0) (- (+ x r) x) (- (- (+ x r) x))))
      (a!5 (and (=> has_lo (>= (+ x r) lo)) (=> has_hi (<= (+ x r) hi))))
      (a!7 (<= (ite (>= (- y x) 0.0) (- y x) (- (- y x))) r))
      (a!8 (not (and (=> has_lo (>= y lo)) (=> has_hi (<= y hi))))))
(let ((a!6 (and a!1 (=> has_lo (>= x (+ lo r))) (=> has_hi (<= x (- hi r))))))
  (or (and a!1 (=> (<= a!2 r) a!3) (=> (<= a!4 r) a!5) (not a!6))
      (and a!6 (or (not a!1) (and a!7 a!8)))))))
(check-sat)
; expected answer: unsat
