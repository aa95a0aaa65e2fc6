; cips-verify theorem thm-4.9
; paper: Thm 4.9; erratum: E11; form: corrected
; scope: any certificate space (horizons only)
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.9 corrected (E11, E6). (a) If the expiry e(l) = l + h(l) is non-decreasing, the greedy sequence
; needs no more regenerations than any valid sequence: by induction l'_k <= l_k (base: l'_1 <= tau_0
; = l_1; step: l'_{k+1} <= e(l'_k) <= e(l_k) = l_{k+1}), hence e(l'_M) <= e(l_M). (b) For a constant
; post-reset horizon tau_R > 0 the minimal count is N = max(0, ceil((T - tau_0) / tau_R)): the
; greedy M-step expiry is tau_0 + M tau_R, which reaches T iff M >= N. (c) The greedy initiations
; satisfy t_{k+1} - t_k = h(l_k) (the period is tau), and with tau_0 >= L_reg and tau_R >= L_reg every
; initiation is >= 0 and not before the previous regeneration took effect (E6).
; Solver: h uninterpreted (monotone expiry as an instance at the pair compared), base, step and
; conclusion of the induction as three disjuncts (the induction itself is the meta-argument); N
; written with correction E11's formula via to_int (floor) and division; nonlinear integer/real arithmetic.
; unsat.
(set-logic ALL)
(declare-fun tau_0 () Real)
(declare-fun L_reg () Real)
(declare-fun h (Real) Real)
(declare-fun l_k () Real)
(declare-fun l_alt_k () Real)
(declare-fun tau_R () Real)
(declare-fun l_greedy () Real)
(declare-fun T () Real)
(declare-fun M () Int)
(declare-fun l_alt_k1 () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= tau_0 0.0))
(assert (>= L_reg 0.0))
(assert (=> (<= l_alt_k l_k) (<= (+ l_alt_k (h l_alt_k)) (+ l_k (h l_k)))))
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
; expected answer: unsat
