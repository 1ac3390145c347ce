# an action named p3, a genome token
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
actions:
  pick:
    params: {x: block, s: support}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [holding(x), clear(s)]
    del: [hand_empty, on(x, s)]
  p3:
    params: {x: block, s: support}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
init: [hand_empty, on(a, table), on(b, a), clear(b), clear(table)]
goal: [on(a, b)]
