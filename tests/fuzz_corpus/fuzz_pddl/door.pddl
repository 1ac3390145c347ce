; A robot fetches a cup through a door it may have to unlock first: negative preconditions
; ("the door is not locked"), a constant and a type hierarchy.
(define (domain door)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room door item - object
          key - item)
  (:constants hall - room)
  (:predicates (at ?r - room)
               (connects ?d - door ?r ?q - room)
               (open ?d - door)
               (locked ?d - door)
               (item-in ?i - item ?r - room)
               (carrying ?i - item)
               (opens ?k - key ?d - door)
               (hand-free))
  (:action unlock
    :parameters (?d - door ?k - key ?r ?q - room)
    :precondition (and (at ?r) (connects ?d ?r ?q) (carrying ?k) (opens ?k ?d) (locked ?d))
    :effect (not (locked ?d)))
  (:action open-door
    :parameters (?d - door ?r ?q - room)
    :precondition (and (at ?r) (connects ?d ?r ?q) (not (locked ?d)) (not (open ?d)))
    :effect (open ?d))
  (:action move
    :parameters (?r ?q - room ?d - door)
    :precondition (and (at ?r) (connects ?d ?r ?q) (open ?d) (not (= ?r ?q)))
    :effect (and (at ?q) (not (at ?r))))
  (:action close-door
    :parameters (?d - door ?r ?q - room)
    :precondition (and (at ?r) (connects ?d ?r ?q) (open ?d))
    :effect (not (open ?d)))
  (:action grab
    :parameters (?i - item ?r - room)
    :precondition (and (at ?r) (item-in ?i ?r) (hand-free))
    :effect (and (carrying ?i) (not (item-in ?i ?r)) (not (hand-free))))
  (:action drop
    :parameters (?i - item ?r - room)
    :precondition (and (at ?r) (carrying ?i))
    :effect (and (item-in ?i ?r) (hand-free) (not (carrying ?i)))))
;;--problem--
; The kitchen door is locked; its key lies in the hall. The cup must end up in the hall with
; the door shut again.
(define (problem fetch-cup)
  (:domain door)
  (:objects kitchen - room
            kitchen-door - door
            cup - item
            brass-key - key)
  (:init (at hall)
         (connects kitchen-door hall kitchen) (connects kitchen-door kitchen hall)
         (locked kitchen-door) (opens brass-key kitchen-door)
         (item-in cup kitchen) (item-in brass-key hall) (hand-free))
  (:goal (and (item-in cup hall) (not (open kitchen-door)))))
