; Reference domain of the grill-then-bin task (data/tasks/grill-then-bin.json): its minimal
; predicates and actions (hand-written).
(define (domain grill-then-bin)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on-table ?x - item) (holding ?x - item) (hand-empty) (in ?x - item ?p - place)
               (cooked ?x - item))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action put-in
    :parameters (?x - item ?p - place)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
  (:action take-out
    :parameters (?x - item ?p - stove)
    :precondition (and (hand-empty) (in ?x ?p))
    :effect (and (holding ?x) (not (hand-empty)) (not (in ?x ?p))))
  (:action cook
    :parameters (?x - item ?s - stove)
    :precondition (and (hand-empty) (in ?x ?s))
    :effect (cooked ?x))
)
