# A kit of four parts: fit_all (needs the jig) fits every part at once, fit_one one part. PA-BT's
# tree from init runs fit_all, so the parts it fits go bare into the tree: when fit_all fails at
# random, the Fallback moves on to fit_one(k1), and k2..k4 have no achiever in the tree
# (tests/planner/failure_closure_test.cpp). drop_jig only makes `jig` not static.
domain: kits
types:
  part: [k1, k2, k3, k4]
predicates:
  fitted: [part]
  bench: []
  jig: []
actions:
  fit_all:
    params: {}
    pre: [bench, jig]
    add: [fitted(k1), fitted(k2), fitted(k3), fitted(k4)]
  fit_one:
    params: {x: part}
    pre: [bench]
    add: [fitted(x)]
  drop_jig:
    params: {}
    pre: [jig]
    del: [jig]
init: [bench, jig]
goal: [fitted(k1), fitted(k2), fitted(k3), fitted(k4)]
