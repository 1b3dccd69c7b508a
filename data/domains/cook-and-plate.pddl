; Oracle domain of the cook-and-plate task: its minimal predicates and actions (hand-written).
(define (domain cook-and-plate)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on ?x - item ?y - object) (on-table ?x - item) (clear ?x - object)
               (holding ?x - item) (hand-empty) (in ?x - item ?p - place) (cooked ?x - item))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (clear ?x) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x)) (not (clear ?x))))
  (:action put-in
    :parameters (?x - item ?p - place)
    :precondition (holding ?x)
    :effect (and (in ?x ?p) (clear ?x) (hand-empty) (not (holding ?x))))
  (:action take-out
    :parameters (?x - item ?p - place)
    :precondition (and (hand-empty) (clear ?x) (in ?x ?p))
    :effect (and (holding ?x) (not (hand-empty)) (not (clear ?x)) (not (in ?x ?p))))
  (:action cook
    :parameters (?x - item ?s - stove)
    :precondition (and (hand-empty) (in ?x ?s))
    :effect (cooked ?x))
  (:action stack
    :parameters (?x - item ?y - item)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (hand-empty) (not (holding ?x)) (not (clear ?y))))
)
