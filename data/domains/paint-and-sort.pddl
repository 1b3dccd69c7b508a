; Reference domain of the paint-and-sort task (data/tasks/paint-and-sort.json): its minimal
; predicates and actions (hand-written).
(define (domain paint-and-sort)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on-table ?x - item) (holding ?x - item) (hand-empty) (in ?x - item ?p - place)
               (painted ?x - item))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action put-in
    :parameters (?x - item ?p - zone)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
  (:action paint
    :parameters (?x - item)
    :precondition (and (hand-empty) (not (painted ?x)))
    :effect (painted ?x))
)
