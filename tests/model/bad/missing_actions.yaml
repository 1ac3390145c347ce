# no actions section
domain: t
types:
  block: [a, b]
  place: [table]
  support: [block, place]
predicates:
  on: [block, support]
  clear: [support]
  holding: [block]
  hand_empty: []
init: [hand_empty, on(a, table), on(b, a), clear(b), clear(table)]
goal: [on(a, b)]
