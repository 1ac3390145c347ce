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
