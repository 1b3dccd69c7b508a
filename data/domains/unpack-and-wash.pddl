; Reference domain of the unpack-and-wash task (data/tasks/unpack-and-wash.json): its minimal
; predicates and actions (hand-written).
(define (domain unpack-and-wash)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (holding ?x - item) (hand-empty) (in ?x - item ?p - place) (clean ?x - item))
  (:action take-out
    :parameters (?x - item ?p - bin)
    :precondition (and (hand-empty) (in ?x ?p))
    :effect (and (holding ?x) (not (hand-empty)) (not (in ?x ?p))))
  (:action put-in
    :parameters (?x - item ?p - sink)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
  (:action wash
    :parameters (?x - item ?s - sink)
    :precondition (and (hand-empty) (in ?x ?s))
    :effect (clean ?x))
)
