;;; Waltz line labelling for CLIPS 6.30, rule for rule as examples/waltz/waltz.fas has it (the
;;; OPS5/CLIPS benchmark after Winston's account of Waltz's algorithm). The benchmark's CLIPS
;;; version calls the C function make_3_junction, which a stock CLIPS does not have; as in
;;; waltz.fas, rules classify a 3-junction from its angles (atan2 below, for y >= 0). Saliences
;;; 10, 5, 0, -10 are waltz.fas's priorities 5, 4, 3, 1; `none` and `no` stand for nil. The
;;; facts come from `gen_waltz N --clips`; bench/run loads this file, the facts, (reset), (run).

(deftemplate stage (slot value))
(deftemplate line (slot p1) (slot p2))
(deftemplate edge (slot p1) (slot p2) (slot joined) (slot label) (slot plotted))
(deftemplate ray (slot bp) (slot p) (slot dx) (slot dy))
(deftemplate angles (slot bp) (slot p1) (slot p2) (slot p3) (slot a12) (slot a13) (slot a23))
(deftemplate shafted (slot bp) (slot barb1) (slot shaft) (slot barb2) (slot sum))
(deftemplate junction (slot type) (slot bp) (slot p1) (slot p2) (slot p3))

;;; The angle of (x, y) for y >= 0, in [0, pi], as C's atan2 gives it.
(deffunction atan2 (?y ?x)
   (if (> ?x 0) then (return (atan (/ ?y ?x))))
   (if (< ?x 0) then (return (+ (pi) (atan (/ ?y ?x)))))
   (if (> ?y 0) then (return (/ (pi) 2.0)))
   (return 0.0))

(deffunction angle (?u1 ?v1 ?u2 ?v2)
   (atan2 (abs (- (* ?u1 ?v2) (* ?v1 ?u2))) (+ (* ?u1 ?u2) (* ?v1 ?v2))))

(defrule reverse_edges
   (stage (value duplicate))
   ?l <- (line (p1 ?p1) (p2 ?p2))
   =>
   (retract ?l)
   (assert (edge (p1 ?p1) (p2 ?p2) (joined false) (label none) (plotted no)))
   (assert (edge (p1 ?p2) (p2 ?p1) (joined false) (label none) (plotted no)))
   (assert (ray (bp ?p1) (p ?p2) (dx (- (div ?p2 100) (div ?p1 100))) (dy (- (mod ?p2 100) (mod ?p1 100)))))
   (assert (ray (bp ?p2) (p ?p1) (dx (- (div ?p1 100) (div ?p2 100))) (dy (- (mod ?p1 100) (mod ?p2 100))))))

(defrule done_reversing (declare (salience -10))
   ?s <- (stage (value duplicate))
   (not (line))
   =>
   (retract ?s)
   (assert (stage (value detect_junctions))))

(defrule make_3_junction (declare (salience 10))
   (stage (value detect_junctions))
   ?e1 <- (edge (p1 ?bp) (p2 ?p1) (joined false) (label ?l1) (plotted ?x1))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2&~?p1) (joined false) (label ?l2) (plotted ?x2))
   ?e3 <- (edge (p1 ?bp) (p2 ?p3&~?p1&~?p2) (joined false) (label ?l3) (plotted ?x3))
   (ray (bp ?bp) (p ?p1) (dx ?u1) (dy ?v1))
   (ray (bp ?bp) (p ?p2) (dx ?u2) (dy ?v2))
   (ray (bp ?bp) (p ?p3) (dx ?u3) (dy ?v3))
   =>
   (retract ?e1 ?e2 ?e3)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined true) (label ?l1) (plotted ?x1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined true) (label ?l2) (plotted ?x2)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined true) (label ?l3) (plotted ?x3)))
   (assert (angles (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3)
                   (a12 (angle ?u1 ?v1 ?u2 ?v2)) (a13 (angle ?u1 ?v1 ?u3 ?v3)) (a23 (angle ?u2 ?v2 ?u3 ?v3)))))

(defrule shaft_p1 (declare (salience 10))
   ?a <- (angles (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3) (a12 ?a12) (a13 ?a13) (a23 ?a23))
   (test (and (< (+ ?a12 ?a13) (+ ?a12 ?a23)) (< (+ ?a12 ?a13) (+ ?a13 ?a23))))
   =>
   (retract ?a)
   (assert (shafted (bp ?bp) (barb1 ?p2) (shaft ?p1) (barb2 ?p3) (sum (+ ?a12 ?a13)))))

(defrule shaft_p3_first (declare (salience 10))
   ?a <- (angles (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3) (a12 ?a12) (a13 ?a13) (a23 ?a23))
   (test (and (< (+ ?a12 ?a13) (+ ?a12 ?a23)) (>= (+ ?a12 ?a13) (+ ?a13 ?a23))))
   =>
   (retract ?a)
   (assert (shafted (bp ?bp) (barb1 ?p1) (shaft ?p3) (barb2 ?p2) (sum (+ ?a13 ?a23)))))

(defrule shaft_p2 (declare (salience 10))
   ?a <- (angles (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3) (a12 ?a12) (a13 ?a13) (a23 ?a23))
   (test (and (>= (+ ?a12 ?a13) (+ ?a12 ?a23)) (< (+ ?a12 ?a23) (+ ?a13 ?a23))))
   =>
   (retract ?a)
   (assert (shafted (bp ?bp) (barb1 ?p1) (shaft ?p2) (barb2 ?p3) (sum (+ ?a12 ?a23)))))

(defrule shaft_p3_second (declare (salience 10))
   ?a <- (angles (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3) (a12 ?a12) (a13 ?a13) (a23 ?a23))
   (test (and (>= (+ ?a12 ?a13) (+ ?a12 ?a23)) (>= (+ ?a12 ?a23) (+ ?a13 ?a23))))
   =>
   (retract ?a)
   (assert (shafted (bp ?bp) (barb1 ?p1) (shaft ?p3) (barb2 ?p2) (sum (+ ?a13 ?a23)))))

(defrule junction_tee (declare (salience 10))
   ?s <- (shafted (bp ?bp) (barb1 ?b1) (shaft ?sh) (barb2 ?b2) (sum ?sum))
   (test (< (abs (- ?sum 3.141592653589793)) 0.001))
   =>
   (retract ?s)
   (assert (junction (type tee) (bp ?bp) (p1 ?b1) (p2 ?sh) (p3 ?b2))))

(defrule junction_fork (declare (salience 10))
   ?s <- (shafted (bp ?bp) (barb1 ?b1) (shaft ?sh) (barb2 ?b2) (sum ?sum))
   (test (and (>= (abs (- ?sum 3.141592653589793)) 0.001) (> ?sum 3.141592653589793)))
   =>
   (retract ?s)
   (assert (junction (type fork) (bp ?bp) (p1 ?b1) (p2 ?sh) (p3 ?b2))))

(defrule junction_arrow (declare (salience 10))
   ?s <- (shafted (bp ?bp) (barb1 ?b1) (shaft ?sh) (barb2 ?b2) (sum ?sum))
   (test (and (>= (abs (- ?sum 3.141592653589793)) 0.001) (<= ?sum 3.141592653589793)))
   =>
   (retract ?s)
   (assert (junction (type arrow) (bp ?bp) (p1 ?b1) (p2 ?sh) (p3 ?b2))))

(defrule make_L
   (stage (value detect_junctions))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2) (joined false) (label ?l2) (plotted ?x2))
   ?e3 <- (edge (p1 ?bp) (p2 ?p3&~?p2) (joined false) (label ?l3) (plotted ?x3))
   (not (edge (p1 ?bp) (p2 ~?p2&~?p3)))
   =>
   (retract ?e2 ?e3)
   (assert (junction (type L) (bp ?bp) (p1 ?p2) (p2 ?p3) (p3 -1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined true) (label ?l2) (plotted ?x2)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined true) (label ?l3) (plotted ?x3))))

(defrule done_detecting (declare (salience -10))
   ?s <- (stage (value detect_junctions))
   (not (edge (joined false)))
   =>
   (retract ?s)
   (assert (stage (value find_initial_boundary))))

(defrule initial_boundary_junction_L
   ?s <- (stage (value find_initial_boundary))
   (junction (type L) (bp ?bp) (p1 ?p1) (p2 ?p2))
   ?e1 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (plotted ?x1))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (plotted ?x2))
   (not (junction (bp ?b&:(> ?b ?bp))))
   =>
   (retract ?s ?e1 ?e2)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (label B) (plotted ?x1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (label B) (plotted ?x2)))
   (assert (stage (value find_second_boundary))))

(defrule initial_boundary_junction_arrow
   ?s <- (stage (value find_initial_boundary))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   ?e1 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (plotted ?x1))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (plotted ?x2))
   ?e3 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j3) (plotted ?x3))
   (not (junction (bp ?b&:(> ?b ?bp))))
   =>
   (retract ?s ?e1 ?e2 ?e3)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (label B) (plotted ?x1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (label plus) (plotted ?x2)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j3) (label B) (plotted ?x3)))
   (assert (stage (value find_second_boundary))))

(defrule second_boundary_junction_L
   ?s <- (stage (value find_second_boundary))
   (junction (type L) (bp ?bp) (p1 ?p1) (p2 ?p2))
   ?e1 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (plotted ?x1))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (plotted ?x2))
   (not (junction (bp ?b&:(< ?b ?bp))))
   =>
   (retract ?s ?e1 ?e2)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (label B) (plotted ?x1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (label B) (plotted ?x2)))
   (assert (stage (value labeling))))

(defrule second_boundary_junction_arrow
   ?s <- (stage (value find_second_boundary))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   ?e1 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (plotted ?x1))
   ?e2 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (plotted ?x2))
   ?e3 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j3) (plotted ?x3))
   (not (junction (bp ?b&:(< ?b ?bp))))
   =>
   (retract ?s ?e1 ?e2 ?e3)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j1) (label B) (plotted ?x1)))
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j2) (label plus) (plotted ?x2)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j3) (label B) (plotted ?x3)))
   (assert (stage (value labeling))))

(defrule match_edge
   (stage (value labeling))
   ?e1 <- (edge (p1 ?p1) (p2 ?p2) (joined ?j1) (label ?label&~none))
   ?e2 <- (edge (p1 ?p2) (p2 ?p1) (joined ?j2) (label none))
   =>
   (retract ?e1 ?e2)
   (assert (edge (p1 ?p1) (p2 ?p2) (joined ?j1) (label ?label) (plotted yes)))
   (assert (edge (p1 ?p2) (p2 ?p1) (joined ?j2) (label ?label) (plotted yes))))

(defrule label_L
   (stage (value labeling))
   (junction (type L) (bp ?p1))
   (edge (p1 ?p1) (p2 ?p2) (label ?l&~none&~B))
   ?e <- (edge (p1 ?p1) (p2 ?p3&~?p2) (joined ?j) (label none) (plotted ?x))
   =>
   (retract ?e)
   (assert (edge (p1 ?p1) (p2 ?p3) (joined ?j) (label B) (plotted ?x))))

(defrule label_tee_A (declare (salience 5))
   (stage (value labeling))
   (junction (type tee) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   ?e3 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j3) (label none) (plotted ?x3))
   ?e4 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j4) (plotted ?x4))
   =>
   (retract ?e3 ?e4)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j3) (label B) (plotted ?x3)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j4) (label B) (plotted ?x4))))

(defrule label_tee_B
   (stage (value labeling))
   (junction (type tee) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   ?e3 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j3) (plotted ?x3))
   ?e4 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j4) (label none) (plotted ?x4))
   =>
   (retract ?e3 ?e4)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j3) (label B) (plotted ?x3)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j4) (label B) (plotted ?x4))))

(defrule label_fork_1
   (stage (value labeling))
   (junction (type fork) (bp ?bp))
   (edge (p1 ?bp) (p2 ?p1) (label plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2&~?p1) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3&~?p2&~?p1) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_fork_2
   (stage (value labeling))
   (junction (type fork) (bp ?bp))
   (edge (p1 ?bp) (p2 ?p1) (label B))
   (edge (p1 ?bp) (p2 ?p2&~?p1) (label minus))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3&~?p2&~?p1) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e5)
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label B) (plotted ?x5))))

(defrule label_fork_3
   (stage (value labeling))
   (junction (type fork) (bp ?bp))
   (edge (p1 ?bp) (p2 ?p1) (label B))
   (edge (p1 ?bp) (p2 ?p2&~?p1) (label B))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3&~?p2&~?p1) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e5)
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label minus) (plotted ?x5))))

(defrule label_fork_4
   (stage (value labeling))
   (junction (type fork) (bp ?bp))
   (edge (p1 ?bp) (p2 ?p1) (label minus))
   (edge (p1 ?bp) (p2 ?p2&~?p1) (label minus))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3&~?p2&~?p1) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e5)
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label minus) (plotted ?x5))))

(defrule label_arrow_1A (declare (salience 5))
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p1) (label ?label&~none&~plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label ?label) (plotted ?x5))))

(defrule label_arrow_1B
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p1) (label ?label&~none&~plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label ?label) (plotted ?x5))))

(defrule label_arrow_2A (declare (salience 5))
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p3) (label ?label&~none&~plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label ?label) (plotted ?x5))))

(defrule label_arrow_2B
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p3) (label ?label&~none&~plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label ?label) (plotted ?x5))))

(defrule label_arrow_3A (declare (salience 5))
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p1) (label plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label minus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_arrow_3B
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p1) (label plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label minus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_arrow_4A (declare (salience 5))
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p3) (label plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label minus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_arrow_4B
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p3) (label plus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p2) (joined ?j4) (label minus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_arrow_5A (declare (salience 5))
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p2) (label minus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j4) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label none) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label plus) (plotted ?x5))))

(defrule label_arrow_5B
   (stage (value labeling))
   (junction (type arrow) (bp ?bp) (p1 ?p1) (p2 ?p2) (p3 ?p3))
   (edge (p1 ?bp) (p2 ?p2) (label minus))
   ?e4 <- (edge (p1 ?bp) (p2 ?p1) (joined ?j4) (label none) (plotted ?x4))
   ?e5 <- (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (plotted ?x5))
   =>
   (retract ?e4 ?e5)
   (assert (edge (p1 ?bp) (p2 ?p1) (joined ?j4) (label plus) (plotted ?x4)))
   (assert (edge (p1 ?bp) (p2 ?p3) (joined ?j5) (label plus) (plotted ?x5))))

(defrule done_labeling (declare (salience -10))
   ?s <- (stage (value labeling))
   =>
   (retract ?s)
   (assert (stage (value plot_remaining_edges))))

(defrule plot_remaining
   (stage (value plot_remaining_edges))
   ?e <- (edge (p1 ?p1) (p2 ?p2) (joined ?j) (label ?label&~none) (plotted no))
   =>
   (retract ?e)
   (assert (edge (p1 ?p1) (p2 ?p2) (joined ?j) (label ?label) (plotted yes)))
   (printout t "plot " ?p1 " " ?p2 " " ?label crlf))

(defrule plot_boundaries
   (stage (value plot_remaining_edges))
   ?e <- (edge (p1 ?p1) (p2 ?p2) (joined ?j) (label none) (plotted no))
   =>
   (retract ?e)
   (assert (edge (p1 ?p1) (p2 ?p2) (joined ?j) (label none) (plotted yes)))
   (printout t "plot " ?p1 " " ?p2 " none" crlf))

(defrule done_plotting (declare (salience -10))
   ?s <- (stage (value plot_remaining_edges))
   (not (edge (plotted no)))
   =>
   (retract ?s)
   (assert (stage (value done))))
