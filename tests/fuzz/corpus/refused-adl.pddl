(define (domain adl) (:requirements :adl)
  (:predicates (p ?x) (q))
  (:action a :parameters (?x) :precondition (or (p ?x) (q))
   :effect (and (when (p ?x) (q)) (forall (?y) (not (p ?y))))))
