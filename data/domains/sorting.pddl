; Oracle domain of the sorting task: its minimal predicates and actions (hand-written).
(define (domain sorting)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on-table ?x - item) (holding ?x - item) (hand-empty) (in ?x - item ?p - place))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action put-in
    :parameters (?x - item ?p - zone)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
)
