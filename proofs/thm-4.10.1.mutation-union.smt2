; cips-verify theorem thm-4.10.1.mutation-union
; paper: Thm 4.10(1); erratum: E7; form: mutation
; scope: any metric space
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Mutation of thm-4.10.1: claim that erosion distributes over UNION exactly. Satisfiable (E7): in 1-D
; A1 = [0, 1], A2 = [1, 2], r = 3/4 make A1 (-) r and A2 (-) r empty while (A1 u A2) (-) r = [3/4, 5/4].
(set-logic QF_UFLRA)
(declare-sort Point 0)
(declare-fun r () Real)
(declare-fun inA2 (Point) Bool)
(declare-fun y2 () Point)
(declare-fun d (Point Point) Real)
(declare-fun x () Point)
(declare-fun inA1 (Point) Bool)
(declare-fun y1 () Point)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= r 0.0))
; negated conclusion
(assert (and (=> (<= (d x y1) r) (or (inA1 y1) (inA2 y1)))
     (=> (<= (d x y2) r) (or (inA1 y2) (inA2 y2)))
     (<= (d x y1) r)
     (not (inA1 y1))
     (<= (d x y2) r)
     (not (inA2 y2))))
(check-sat)
; expected answer: sat
