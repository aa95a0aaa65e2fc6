; cips-verify theorem thm-4.9.mutation-no-monotone-expiry
; paper: Thm 4.9; erratum: E11; form: mutation
; scope: horizons only
; expected: sat: the statement is refuted (the model is a counterexample)
;
; Mutation of thm-4.9: drop the monotonicity of the expiry l + h(l). Satisfiable: the induction step
; l'_{k+1} <= l_{k+1} fails (the published counterexample).
(set-logic ALL)
(declare-fun tau_0 () Real)
(declare-fun L_reg () Real)
(declare-fun tau_R () Real)
(declare-fun l_greedy () Real)
(declare-fun h (Real) Real)
(declare-fun T () Real)
(declare-fun M () Int)
(declare-fun l_k () Real)
(declare-fun l_alt_k () Real)
(declare-fun l_alt_k1 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= tau_0 0.0))
(assert (>= L_reg 0.0))
(assert (> tau_R 0.0))
(assert (>= tau_0 L_reg))
(assert (>= tau_R L_reg))
; negated conclusion
(assert (let ((a!1 (and (<= l_alt_k l_k)
                (<= l_alt_k1 (+ l_alt_k (h l_alt_k)))
                (> l_alt_k1 (+ l_k (h l_k)))))
      (a!2 (and (<= l_alt_k l_k)
                (>= (+ l_alt_k (h l_alt_k)) T)
                (< (+ l_k (h l_k)) T)))
      (a!3 (to_int (- (/ (- T tau_0) tau_R))))
      (a!5 (>= (+ tau_0 (* (to_real M) tau_R)) T))
      (a!7 (- (- (+ l_greedy (h l_greedy)) L_reg) (- l_greedy L_reg)))
      (a!8 (and (>= l_greedy 0.0) (< (- (+ l_greedy tau_R) L_reg) l_greedy))))
(let ((a!4 (to_real (ite (>= (- a!3) 0) (- a!3) 0)))
      (a!6 (< M (ite (>= (- a!3) 0) (- a!3) 0))))
  (or (and (<= l_alt_k tau_0) (= l_k tau_0) (> l_alt_k l_k))
      a!1
      a!2
      (< (+ tau_0 (* a!4 tau_R)) T)
      (and (>= M 0) a!5 a!6)
      (distinct a!7 (h l_greedy))
      (< (- tau_0 L_reg) 0.0)
      a!8))))
(check-sat)
; expected answer: sat
