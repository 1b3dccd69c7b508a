;; Typed gripper with either-typed parameters, a negative precondition and an inequality.
(define (domain ROOMS)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room corridor - place
          ball box - item)
  (:predicates (at-robby ?p - place)
               (at ?i - item ?p - place)
               (carrying ?i - item)
               (locked ?p - (either room corridor)))
  (:action move
    :parameters (?from ?to - place)
    :precondition (and (at-robby ?from) (not (= ?from ?to)) (not (locked ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?i - (either ball box) ?p - place)
    :precondition (and (at ?i ?p) (at-robby ?p))
    :effect (and (carrying ?i) (not (at ?i ?p))))
  (:action drop
    :parameters (?i - item ?p - place)
    :precondition (and (carrying ?i) (at-robby ?p))
    :effect (and (at ?i ?p) (not (carrying ?i)))))
