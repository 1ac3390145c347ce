# Three pigeons, two holes: no pairwise mutex proves it unsolvable, exhaustive search does.
domain: pigeonhole
types:
  pigeon: [p_a, p_b, p_c]
  hole: [h_1, h_2]
predicates:
  free: [hole]
  outside: [pigeon]
  housed: [pigeon]
actions:
  house:
    params: {x: pigeon, h: hole}
    pre: [outside(x), free(h)]
    add: [housed(x)]
    del: [outside(x), free(h)]
init: [free(h_1), free(h_2), outside(p_a), outside(p_b), outside(p_c)]
goal: [housed(p_a), housed(p_b), housed(p_c)]
