; Typed blocksworld with a hand and a table constant (helper test domain).
(define (domain Blocks)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types block - thing hand)
  (:constants table - thing)
  (:predicates (on ?x - block ?y - thing)
               (clear ?x - thing)
               (holding ?x - block)
               (empty))
  (:action pick
    :parameters (?x - block ?y - thing)
    :precondition (and (on ?x ?y) (clear ?x) (empty))
    :effect (and (holding ?x) (clear ?y) (not (on ?x ?y)) (not (clear ?x)) (not (empty))))
  (:action put
    :parameters (?x - block ?y - thing)
    :precondition (and (holding ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (clear ?x) (empty) (clear table)
                 (not (holding ?x)) (not (clear ?y)))))
