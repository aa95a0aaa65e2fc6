; cips-verify theorem thm-4.7.2d-max
; paper: Thm 4.7; erratum: none; form: corrected
; scope: 2-D, max norm, every closed box
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.7 in 2-D with the max norm, S a closed box (sides with finite or infinite ends, not the whole
; plane): the signed distance is min over the finite sides of the 1-D signed distances; (a) it is
; negative exactly outside S, (b) it is 1-Lipschitz for the max norm, (c) positive in int(S).
; Solver: linear arithmetic, all parameters symbolic. unsat. (The horizon equality (a') then follows
; from (a) exactly as in 1-D.)
(set-logic QF_LRA)
(declare-fun s1_hi () Real)
(declare-fun s1_lo () Real)
(declare-fun s1_has_hi () Bool)
(declare-fun s1_has_lo () Bool)
(declare-fun s2_hi () Real)
(declare-fun s2_lo () Real)
(declare-fun s2_has_hi () Bool)
(declare-fun s2_has_lo () Bool)
(declare-fun a2 () Real)
(declare-fun a1 () Real)
(declare-fun b2 () Real)
(declare-fun b1 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and s1_has_lo s1_has_hi) (<= s1_lo s1_hi)))
(assert (=> (and s2_has_lo s2_has_hi) (<= s2_lo s2_hi)))
(assert (or s1_has_lo s1_has_hi s2_has_lo s2_has_hi))
; negated conclusion
(assert (let ((a!1 (ite s1_has_hi
                (ite (<= (- a1 s1_lo) (- s1_hi a1)) (- a1 s1_lo) (- s1_hi a1))
                (- a1 s1_lo)))
      (a!2 (ite s2_has_hi
                (ite (<= (- a2 s2_lo) (- s2_hi a2)) (- a2 s2_lo) (- s2_hi a2))
                (- a2 s2_lo)))
      (a!5 (not (and (=> s1_has_lo (>= a1 s1_lo))
                     (=> s1_has_hi (<= a1 s1_hi))
                     (=> s2_has_lo (>= a2 s2_lo))
                     (=> s2_has_hi (<= a2 s2_hi)))))
      (a!6 (ite s1_has_hi
                (ite (<= (- b1 s1_lo) (- s1_hi b1)) (- b1 s1_lo) (- s1_hi b1))
                (- b1 s1_lo)))
      (a!7 (ite s2_has_hi
                (ite (<= (- b2 s2_lo) (- s2_hi b2)) (- b2 s2_lo) (- s2_hi b2))
                (- b2 s2_lo)))
      (a!10 (ite (>= (- a1 b1) 0.0) (- a1 b1) (- (- a1 b1))))
      (a!11 (ite (>= (- a2 b2) 0.0) (- a2 b2) (- (- a2 b2)))))
(let ((a!3 (ite (<= (ite s1_has_lo a!1 (- s1_hi a1))
                    (ite s2_has_lo a!2 (- s2_hi a2)))
                (ite s1_has_lo a!1 (- s1_hi a1))
                (ite s2_has_lo a!2 (- s2_hi a2))))
      (a!8 (ite (<= (ite s1_has_lo a!6 (- s1_hi b1))
                    (ite s2_has_lo a!7 (- s2_hi b2)))
                (ite s1_has_lo a!6 (- s1_hi b1))
                (ite s2_has_lo a!7 (- s2_hi b2)))))
(let ((a!4 (ite (or s1_has_lo s1_has_hi)
                (ite (or s2_has_lo s2_has_hi)
                     a!3
                     (ite s1_has_lo a!1 (- s1_hi a1)))
                (ite s2_has_lo a!2 (- s2_hi a2))))
      (a!9 (ite (or s1_has_lo s1_has_hi)
                (ite (or s2_has_lo s2_has_hi)
                     a!8
                     (ite s1_has_lo a!6 (- s1_hi b1)))
                (ite s2_has_lo a!7 (- s2_hi b2)))))
(let ((a!12 (> (ite (>= (- a!4 a!9) 0.0) (- a!4 a!9) (- (- a!4 a!9)))
               (ite (>= a!10 a!11) a!10 a!11))))
  (or (distinct (< a!4 0.0) a!5)
      a!12
      (and (=> s1_has_lo (> a1 s1_lo))
           (=> s1_has_hi (< a1 s1_hi))
           (=> s2_has_lo (> a2 s2_lo))
           (=> s2_has_hi (< a2 s2_hi))
           (<= a!4 0.0))))))))
(check-sat)
; expected answer: unsat
