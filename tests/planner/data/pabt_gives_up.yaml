# Random STRIPS task (tests/planner/random_strips_gen.hpp, seed 143, 20 literals, 40 actions):
# PA-BT gives up on it (an expansion cycle), the complete search solves it.
domain: random_143
types:
  thing: [token]
predicates:
  q0: []
  q1: []
  q2: []
  q3: []
  q4: []
  q5: []
  q6: []
  q7: []
  q8: []
  q9: []
  q10: []
  q11: []
  q12: []
  q13: []
  q14: []
  q15: []
  q16: []
  q17: []
  q18: []
  q19: []
actions:
  act0:
    pre: [q1, q5, q11]
    add: [q3]
    del: [q18]
  act1:
    pre: [q8]
    add: [q12]
    del: [q3, q4]
  act2:
    pre: [q3, q5, q18]
    add: [q10, q19]
    del: [q6]
  act3:
    pre: [q3, q4, q18]
    add: [q14]
  act4:
    pre: [q19]
    add: [q3, q4]
    del: [q5]
  act5:
    pre: [q15, q19]
    add: [q5]
  act6:
    pre: [q17]
    add: [q7, q13]
    del: [q4]
  act7:
    pre: [q10, q16]
    add: [q13]
    del: [q10, q14]
  act8:
    pre: [q7, q15, q17]
    add: [q0, q13]
    del: [q9]
  act9:
    pre: [q4, q6]
    add: [q13, q14]
  act10:
    pre: [q8, q10, q17]
    add: [q1]
    del: [q16, q17]
  act11:
    pre: [q4, q19]
    add: [q0, q10]
    del: [q18]
  act12:
    pre: [q7, q10, q18]
    add: [q1]
    del: [q10]
  act13:
    pre: [q10, q12, q16]
    add: [q19]
  act14:
    pre: [q0, q15]
    add: [q4, q11]
  act15:
    pre: [q7, q11]
    add: [q4]
  act16:
    pre: [q3, q5, q16]
    add: [q10, q19]
    del: [q3, q18]
  act17:
    pre: [q13]
    add: [q12]
    del: [q9]
  act18:
    pre: [q4, q6, q10]
    add: [q7]
    del: [q13, q14]
  act19:
    pre: [q5]
    add: [q11]
    del: [q12, q13]
  act20:
    pre: [q11]
    add: [q18]
    del: [q3, q11]
  act21:
    pre: [q3, q13, q14]
    add: [q4]
  act22:
    pre: [q18]
    add: [q4, q14]
    del: [q9]
  act23:
    pre: [q0, q13, q17]
    add: [q3, q6]
    del: [q2]
  act24:
    pre: [q1]
    add: [q13, q15]
  act25:
    pre: [q0, q7, q15]
    add: [q1]
  act26:
    pre: [q4, q19]
    add: [q17]
    del: [q11]
  act27:
    pre: [q13]
    add: [q4]
    del: [q1]
  act28:
    pre: [q1, q10]
    add: [q9]
  act29:
    pre: [q7, q14, q19]
    add: [q12, q15]
    del: [q9]
  act30:
    pre: [q9]
    add: [q6, q10]
    del: [q3]
  act31:
    pre: [q19]
    add: [q8, q10]
    del: [q15]
  act32:
    pre: [q6, q12, q17]
    add: [q7]
    del: [q10]
  act33:
    pre: [q0, q19]
    add: [q2]
    del: [q7]
  act34:
    pre: [q1, q3]
    add: [q17]
  act35:
    pre: [q9]
    add: [q13]
    del: [q5]
  act36:
    pre: [q3, q14, q19]
    add: [q6]
    del: [q17]
  act37:
    pre: [q1, q16]
    add: [q15]
    del: [q5, q14]
  act38:
    pre: [q1, q4, q7]
    add: [q12]
    del: [q9]
  act39:
    pre: [q0, q16, q19]
    add: [q17]
    del: [q16]
init: [q2, q3, q9, q10, q13, q14, q18]
goal: [q4, q7]
