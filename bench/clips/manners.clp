;;; Miss Manners (Brant, Grose, Lofaso, Miranker 1991) for CLIPS 6.30: the benchmark's CLIPS
;;; version, with saliences where it relies on conflict resolution to run make_path before
;;; path_done and are_we_done before continue (examples/manners/manners.fas says the same with
;;; priorities), so both search the same seatings. The facts come from
;;; `gen_manners N --clips` (a deffacts); bench/run loads this file, the facts, (reset), (run).

(deftemplate guest (slot name) (slot sex) (slot hobby))
(deftemplate last_seat (slot seat))
(deftemplate seating (slot seat1) (slot name1) (slot name2) (slot seat2) (slot id) (slot pid) (slot path_done))
(deftemplate context (slot state))
(deftemplate path (slot id) (slot name) (slot seat))
(deftemplate chosen (slot id) (slot name) (slot hobby))
(deftemplate count (slot c))

(defrule assign_first_seat
   ?f1 <- (context (state start_up))
   (guest (name ?n))
   ?f3 <- (count (c ?c))
   =>
   (assert (seating (seat1 1) (name1 ?n) (name2 ?n) (seat2 1) (id ?c) (pid 0) (path_done yes)))
   (assert (path (id ?c) (name ?n) (seat 1)))
   (retract ?f1 ?f3)
   (assert (count (c (+ ?c 1))))
   (assert (context (state assign_seats))))

(defrule find_seating
   ?f1 <- (context (state assign_seats))
   (seating (seat2 ?seat2) (name2 ?n2) (id ?id) (path_done yes))
   (guest (name ?n2) (sex ?s1) (hobby ?h1))
   (guest (name ?g2) (sex ?s2&~?s1) (hobby ?h1))
   ?f5 <- (count (c ?c))
   (not (path (id ?id) (name ?g2)))
   (not (chosen (id ?id) (name ?g2) (hobby ?h1)))
   =>
   (assert (seating (seat1 ?seat2) (name1 ?n2) (name2 ?g2) (seat2 (+ ?seat2 1)) (id ?c) (pid ?id) (path_done no)))
   (assert (path (id ?c) (name ?g2) (seat (+ ?seat2 1))))
   (assert (chosen (id ?id) (name ?g2) (hobby ?h1)))
   (retract ?f1 ?f5)
   (assert (count (c (+ ?c 1))))
   (assert (context (state make_path))))

(defrule make_path (declare (salience 2))
   (context (state make_path))
   (seating (id ?id) (pid ?pid) (path_done no))
   (path (id ?pid) (name ?n1) (seat ?s))
   (not (path (id ?id) (name ?n1)))
   =>
   (assert (path (id ?id) (name ?n1) (seat ?s))))

(defrule path_done (declare (salience 1))
   ?f1 <- (context (state make_path))
   ?f2 <- (seating (path_done no))
   =>
   (modify ?f2 (path_done yes))
   (retract ?f1)
   (assert (context (state check_done))))

(defrule are_we_done (declare (salience 2))
   ?f1 <- (context (state check_done))
   (last_seat (seat ?l))
   (seating (seat2 ?l))
   =>
   (retract ?f1)
   (assert (context (state print_results))))

(defrule continue (declare (salience 1))
   ?f1 <- (context (state check_done))
   =>
   (retract ?f1)
   (assert (context (state assign_seats))))

(defrule print_results
   (context (state print_results))
   (last_seat (seat ?l))
   (seating (seat2 ?l) (id ?id))
   (path (id ?id) (name ?name) (seat ?seat))
   =>
   (printout t "seated " ?seat " " ?name crlf))
