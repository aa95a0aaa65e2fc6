; cips-verify theorem thm-4.5
; paper: Thm 4.5; erratum: E9; form: corrected
; scope: (1) any metric space; (2) 1-D, every closed interval with a boundary, any modulus
; expected: unsat: the statement is proved (its negation has no model)
;
; Thm 4.5 corrected (E9). (1) In any metric space: if a policy intervening at T is safe (C(t) in A for
; all t in [0, T]) then T <= tau = inf{t : C(t) not in A}. (2) 1-D, against the worst case: from a
; reset point x in A, the worst-case trajectory c(s) = x -+ w(s) (toward the nearest end of A, w
; strictly increasing) and a worst-case-safe action time t_pi (w(t_pi) <= sd(x)), the sub-level set
; A_pi = {y in A : sd(y) >= sd(c(t_pi))} contains c(s) exactly for s <= t_pi: its first exit time is
; t_pi, as Thm 4.5(2) claims.
; Proof idea: (1) if T > tau, the infimum's approximation property gives an exit time in [tau, T).
; (2) sd(c(s)) = sd(x) - w(s), so c(s) is in A_pi iff w(s) <= w(t_pi) iff s <= t_pi.
; Solver: (1) uninterpreted points, distance and set, the infimum used at eps = T - tau; (2) A a
; closed interval with a boundary, w uninterpreted, monotone and strictly increasing at the
; arguments used. unsat.
(set-logic QF_UFLRA)
(declare-sort Point 0)
(declare-fun tau () Real)
(declare-fun inA (Point) Bool)
(declare-fun c (Real) Point)
(declare-fun exit (Real) Real)
(declare-fun T () Real)
(declare-fun hi () Real)
(declare-fun lo () Real)
(declare-fun has_hi () Bool)
(declare-fun has_lo () Bool)
(declare-fun x () Real)
(declare-fun t_pi () Real)
(declare-fun s () Real)
(declare-fun w (Real) Real)
; hypotheses (universal ones instantiated at the terms the proof uses)
(assert (>= tau 0.0))
(assert (let ((a!1 (inA (c (exit (- T tau))))))
(let ((a!2 (and (<= tau (exit (- T tau))) (< (exit (- T tau)) T) (not a!1))))
  (=> (> (- T tau) 0.0) a!2))))
(assert (let ((a!1 (and (>= (exit (- T tau)) 0.0) (<= (exit (- T tau)) T)))
      (a!2 (inA (c (exit (- T tau))))))
  (=> a!1 a!2)))
(assert (=> (and has_lo has_hi) (<= lo hi)))
(assert (or has_lo has_hi))
(assert (and (=> has_lo (>= x lo)) (=> has_hi (<= x hi))))
(assert (>= t_pi 0.0))
(assert (>= s 0.0))
(assert (let ((a!1 (ite has_hi (ite (<= (- x lo) (- hi x)) (- x lo) (- hi x)) (- x lo))))
  (<= (w t_pi) (ite has_lo a!1 (- hi x)))))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 s) (<= (w 0.0) (w s)))))
(assert (and (= (w 0.0) 0.0) (=> (<= 0.0 t_pi) (<= (w 0.0) (w t_pi)))))
(assert (=> (and (>= s 0.0) (<= s t_pi)) (<= (w s) (w t_pi))))
(assert (=> (> s t_pi) (> (w s) (w t_pi))))
; negated conclusion
(assert (let ((a!1 (or (and has_lo (not has_hi))
               (and has_lo has_hi (<= (- x lo) (- hi x))))))
(let ((a!2 (ite a!1 (- x (w s)) (+ x (w s))))
      (a!4 (ite a!1 (- x (w t_pi)) (+ x (w t_pi)))))
(let ((a!3 (ite has_hi
                (ite (<= (- a!2 lo) (- hi a!2)) (- a!2 lo) (- hi a!2))
                (- a!2 lo)))
      (a!5 (ite has_hi
                (ite (<= (- a!4 lo) (- hi a!4)) (- a!4 lo) (- hi a!4))
                (- a!4 lo))))
(let ((a!6 (and (=> has_lo (>= a!2 lo))
                (=> has_hi (<= a!2 hi))
                (>= (ite has_lo a!3 (- hi a!2)) (ite has_lo a!5 (- hi a!4))))))
  (or (> T tau) (and (<= s t_pi) (not a!6)) (and (> s t_pi) a!6)))))))
(check-sat)
; expected answer: unsat
