# Four 3-brick towers (12 bricks) on the corners of a 16 cm square, each upper brick pressed;
# each tower's bricks start on a 7 cm arc on the outer side of its spot.
domain: towers4x3
types:
  brick: [r1, g1, b1, r2, g2, b2, r3, g3, b3, r4, g4, b4]
  table_top: [table]          # the table holds any number of bricks (clear(table) always holds)
  spot: [spot_1, spot_2, spot_3, spot_4]
  place: [table_top, spot]
  stackable: [brick, spot]    # what place puts a brick on: it deletes clear(s)
  support: [brick, place]
predicates:
  on: [brick, support]
  clear: [support]
  holding: [brick]
  hand_empty: []
  pressed: [brick]           # studs merged with the brick below
actions:
  pick:
    params: {x: brick, s: support}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [holding(x), clear(s)]
    del: [hand_empty, on(x, s), pressed(x)]
  place:
    params: {x: brick, s: stackable}
    pre: [holding(x), clear(s)]
    add: [on(x, s), hand_empty]
    del: [holding(x), clear(s)]
  place_on_table:               # deletes nothing of the table, as in the physics world
    params: {x: brick, t: table_top}
    pre: [holding(x)]
    add: [on(x, t), hand_empty]
    del: [holding(x)]
  press:
    params: {x: brick, s: brick}
    pre: [hand_empty, clear(x), on(x, s)]
    add: [pressed(x)]
    del: []
init: [hand_empty, on(r1, table), on(g1, table), on(b1, table), on(r2, table), on(g2, table),
       on(b2, table), on(r3, table), on(g3, table), on(b3, table), on(r4, table), on(g4, table),
       on(b4, table), clear(r1), clear(g1), clear(b1), clear(r2), clear(g2), clear(b2), clear(r3),
       clear(g3), clear(b3), clear(r4), clear(g4), clear(b4), clear(table), clear(spot_1),
       clear(spot_2), clear(spot_3), clear(spot_4)]
goal: [on(r1, spot_1), on(g1, r1), on(b1, g1), on(r2, spot_2), on(g2, r2), on(b2, g2), on(r3, spot_3),
       on(g3, r3), on(b3, g3), on(r4, spot_4), on(g4, r4), on(b4, g4), pressed(g1), pressed(b1),
       pressed(g2), pressed(b2), pressed(g3), pressed(b3), pressed(g4), pressed(b4)]

# The Simbody scene (btforge/sim/scene_config.hpp, docs/file-formats.md "The physics: section").
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}     # a 2x2 Duplo brick, studs excluded
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0, press_force: 3.0}   # carry_height derived
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    r1: {start: [-0.1497, -0.0739, 0]}
    g1: {start: [-0.1295, -0.1295, 0]}
    b1: {start: [-0.0739, -0.1497, 0]}
    r2: {start: [0.0739, -0.1497, 0]}
    g2: {start: [0.1295, -0.1295, 0]}
    b2: {start: [0.1497, -0.0739, 0]}
    r3: {start: [0.1497, 0.0739, 0]}
    g3: {start: [0.1295, 0.1295, 0]}
    b3: {start: [0.0739, 0.1497, 0]}
    r4: {start: [-0.0739, 0.1497, 0]}
    g4: {start: [-0.1295, 0.1295, 0]}
    b4: {start: [-0.1497, 0.0739, 0]}
  places:
    table: {kind: table}
    spot_1: {kind: spot, at: [-0.080, -0.080, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_2: {kind: spot, at: [0.080, -0.080, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_3: {kind: spot, at: [0.080, 0.080, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_4: {kind: spot, at: [-0.080, 0.080, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
