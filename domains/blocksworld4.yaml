# Blocksworld with the classic four operators (pickup, putdown, stack, unstack) and a table
# that always has room. Four blocks: c sits on a, the others on the table; build the tower
# a on b on c on d, d on the table.
domain: blocksworld4
types:
  block: [a, b, c, d]
predicates:
  on: [block, block]       # on(x, y): x stands directly on y
  ontable: [block]
  clear: [block]           # nothing stands on the block
  holding: [block]
  hand_empty: []
actions:
  pickup:                  # from the table
    params: {x: block}
    pre: [hand_empty, clear(x), ontable(x)]
    add: [holding(x)]
    del: [hand_empty, clear(x), ontable(x)]
  putdown:                 # onto the table
    params: {x: block}
    pre: [holding(x)]
    add: [ontable(x), clear(x), hand_empty]
    del: [holding(x)]
  stack:                   # x onto y
    params: {x: block, y: block}
    pre: [holding(x), clear(y)]
    add: [on(x, y), clear(x), hand_empty]
    del: [holding(x), clear(y)]
  unstack:                 # x off y
    params: {x: block, y: block}
    pre: [hand_empty, clear(x), on(x, y)]
    add: [holding(x), clear(y)]
    del: [hand_empty, clear(x), on(x, y)]
init: [hand_empty, ontable(a), on(c, a), ontable(b), ontable(d), clear(c), clear(b), clear(d)]
goal: [on(a, b), on(b, c), on(c, d)]
