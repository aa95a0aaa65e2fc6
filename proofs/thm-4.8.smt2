; cips-verify theorem thm-4.8
; paper: Thm 4.8; erratum: E6; form: corrected
; scope: 1-D, every closed interval with a boundary, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.8 corrected (E1, E6), 1-D, any modulus, open loop from a reset point x in A: let
; tau* = tau*(x) (w(tau*) <= sd(x), and w(s) > sd(x) for s > tau*) and L_reg <= tau*. Then
; (safe) every admissible trajectory from x stays in A until a regeneration initiated at any
; t <= t_r = tau* - L_reg lands; (optimal) for any t > t_r the worst-case trajectory x -+ w(s) is
; admissible and leaves A before t + L_reg; (realizable) t_r >= 0. Rounding t_r down to the sampling
; grid keeps safety and is optimal among grid times (both facts are instances of the first two).
; Proof idea: |c(s) - x| <= w(s) <= w(tau*) <= sd(x) for s <= tau*; the worst case is admissible by
; subadditivity and is outside A at s = (tau* + t + L_reg) / 2 > tau*.
; Solver: A a closed interval with a boundary, w uninterpreted (w(0) = 0, monotone, subadditive at the
; arguments used, the sup property of tau* at one point), c uninterpreted. unsat.
(set-logic QF_UFLRA)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun x () Real)
(declare-fun tau_star () Real)
(declare-fun L_reg () Real)
(declare-fun w (Real) Real)
(declare-fun t_late () Real)
(declare-fun c (Real) Real)
(declare-fun s () Real)
(declare-fun s1 () Real)
(declare-fun s2 () Real)
(declare-fun t () Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (or has_lo has_hi))
(assert (and (=> has_lo (>= x lo)) (=> has_hi (<= x hi))))
(assert (>= tau_star 0.0))
(assert (>= L_reg 0.0))
(assert (<= L_reg tau_star))
(assert (let ((a!1 (ite has_hi (ite (<= (- x lo) (- hi x)) (- x lo) (- hi x)) (- x lo))))
  (<= (w tau_star) (ite has_lo a!1 (- hi x)))))
(assert (let ((a!1 (ite has_hi (ite (<= (- x lo) (- hi x)) (- x lo) (- hi x)) (- x lo))))
(let ((a!2 (> (w (/ (+ tau_star t_late L_reg) 2.0)) (ite has_lo a!1 (- hi x)))))
  (=> (> (/ (+ tau_star t_late L_reg) 2.0) tau_star) a!2))))
(assert (= (c 0.0) x))
(assert (let ((a!1 (ite (>= (- (c s) (c 0.0)) 0.0)
                (- (c s) (c 0.0))
                (- (- (c s) (c 0.0))))))
  (=> (<= 0.0 s) (<= a!1 (w (- s 0.0))))))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 s) (<= (w 0.0) (w s)))))
(assert (=> (and (>= s 0.0) (<= s tau_star)) (<= (w s) (w tau_star))))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 s1) (<= (w 0.0) (w s1)))))
(assert (=> (and (>= s1 0.0) (<= s1 s2)) (<= (w s1) (w s2))))
(assert (let ((a!1 (and (>= s1 0.0) (>= (- s2 s1) 0.0) (= s2 (+ s1 (- s2 s1)))))
      (a!2 (<= (w s2) (+ (w s1) (w (- s2 s1))))))
  (=> a!1 a!2)))
; negated conclusion
(assert (let ((a!1 (and (=> has_lo (>= (c s) lo)) (=> has_hi (<= (c s) hi))))
      (a!2 (or (and has_lo (not has_hi))
               (and has_lo has_hi (<= (- x lo) (- hi x)))))
      (a!3 (- x (w (/ (+ tau_star t_late L_reg) 2.0))))
      (a!4 (+ x (w (/ (+ tau_star t_late L_reg) 2.0)))))
(let ((a!5 (and (=> has_lo (>= (ite a!2 a!3 a!4) lo))
                (=> has_hi (<= (ite a!2 a!3 a!4) hi))))
      (a!6 (- (ite a!2 (- x (w s2)) (+ x (w s2)))
              (ite a!2 (- x (w s1)) (+ x (w s1))))))
(let ((a!7 (and (>= s1 0.0)
                (<= s1 s2)
                (> (ite (>= a!6 0.0) a!6 (- a!6)) (w (- s2 s1))))))
  (or (and (>= t 0.0)
           (<= t (- tau_star L_reg))
           (>= s 0.0)
           (<= s (+ t L_reg))
           (not a!1))
      (and (> t_late (- tau_star L_reg)) (or a!5 a!7))
      (< (- tau_star L_reg) 0.0))))))
(check-sat)
; expected answer: unsat
