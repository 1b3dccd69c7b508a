; Oracle domain of the painting task: its minimal predicates and actions (hand-written).
(define (domain painting)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (painted ?x - item))
  (:action paint
    :parameters (?x - item)
    :precondition (not (painted ?x))
    :effect (painted ?x))
)
