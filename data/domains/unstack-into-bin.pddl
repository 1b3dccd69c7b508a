; Reference domain of the unstack-into-bin task (data/tasks/unstack-into-bin.json): its minimal
; predicates and actions (hand-written).
(define (domain unstack-into-bin)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on ?x - item ?y - object) (on-table ?x - item) (clear ?x - object)
               (holding ?x - item) (hand-empty) (in ?x - item ?p - place))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (clear ?x) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x)) (not (clear ?x))))
  (:action unstack
    :parameters (?x - item ?y - item)
    :precondition (and (hand-empty) (clear ?x) (on ?x ?y))
    :effect (and (holding ?x) (clear ?y) (not (hand-empty)) (not (clear ?x)) (not (on ?x ?y))))
  (:action put-in
    :parameters (?x - item ?p - bin)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
)
