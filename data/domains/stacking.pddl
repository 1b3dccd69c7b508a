; Oracle domain of the stacking task: its minimal predicates and actions (hand-written).
(define (domain stacking)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on ?x - item ?y - object) (on-table ?x - item) (clear ?x - object)
               (holding ?x - item) (hand-empty))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (clear ?x) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x)) (not (clear ?x))))
  (:action stack
    :parameters (?x - item ?y - item)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (hand-empty) (not (holding ?x)) (not (clear ?y))))
)
