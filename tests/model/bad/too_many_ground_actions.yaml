# the reachable grounding exceeds --max-ground (1000 in the corpus test): swap always applies
domain: big
types:
  thing: [o0, o1, o2, o3, o4, o5, o6, o7, o8, o9, o10, o11, o12, o13, o14, o15, o16, o17, o18, o19, o20, o21, o22, o23, o24, o25, o26, o27, o28, o29, o30, o31, o32, o33, o34, o35, o36, o37, o38, o39]
predicates:
  near: [thing, thing]
actions:
  swap:
    params: {x: thing, y: thing}
    pre: []
    add: [near(y, x)]
init: [near(o1, o2)]
goal: [near(o2, o1)]
