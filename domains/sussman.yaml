# The Sussman anomaly (Sussman 1975): c sits on a, b on its own; build a on b on c. Achieving
# the goals one at a time in either order undoes the other: on(a,b) first buries c under a and
# b, on(b,c) first buries a under c and b. A planner has to interleave: c away first, then b
# onto c, then a onto b (six actions).
domain: sussman
types:
  block: [a, b, c]
  place: [table1, table2, table3]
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
  place:
    params: {x: block, s: support}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
init: [hand_empty, on(c, a), on(a, table1), on(b, table2), clear(c), clear(b), clear(table3)]
goal: [on(a, b), on(b, c)]
