; Oracle domain of the labeling task: its minimal predicates and actions (hand-written).
(define (domain labeling)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on ?x - item ?y - object) (on-table ?x - item) (clear ?x - object)
               (holding ?x - item) (hand-empty) (labeled ?x - item))
  (:action pick
    :parameters (?x - item)
    :precondition (and (hand-empty) (clear ?x) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x)) (not (clear ?x))))
  (:action unstack
    :parameters (?x - item ?y - item)
    :precondition (and (hand-empty) (clear ?x) (on ?x ?y))
    :effect (and (holding ?x) (clear ?y) (not (hand-empty)) (not (clear ?x)) (not (on ?x ?y))))
  (:action put-down
    :parameters (?x - item)
    :precondition (holding ?x)
    :effect (and (on-table ?x) (clear ?x) (hand-empty) (not (holding ?x))))
  (:action label
    :parameters (?x - block ?p - pen)
    :precondition (and (holding ?p) (clear ?x))
    :effect (labeled ?x))
)
