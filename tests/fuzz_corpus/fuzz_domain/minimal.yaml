domain: tiny
types:
  thing: [a]
predicates:
  done: []
actions:
  finish:
    params: {}
    pre: []
    add: [done]
    del: []
init: []
goal: [done]
