# Sixteen bricks of four sizes built into four towers, each a 2x4 brick, a 2x2, a tall 2x2 and
# a small 1x1 from the bottom up, each upper brick pressed; each brick has its own size and
# mass (physics.bricks.NAME.size, .mass; the 2x2 ones take physics.brick's).
domain: mixed16
types:
  brick: [long1, square1, tall1, small1, long2, square2, tall2, small2, long3, square3, tall3, small3, long4, square4, tall4, small4]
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
init: [hand_empty, on(long1, table), on(square1, table), on(tall1, table), on(small1, table),
       on(long2, table), on(square2, table), on(tall2, table), on(small2, table), on(long3, table),
       on(square3, table), on(tall3, table), on(small3, table), on(long4, table), on(square4, table),
       on(tall4, table), on(small4, table), clear(long1), clear(square1), clear(tall1), clear(small1),
       clear(long2), clear(square2), clear(tall2), clear(small2), clear(long3), clear(square3),
       clear(tall3), clear(small3), clear(long4), clear(square4), clear(tall4), clear(small4),
       clear(table), clear(spot_1), clear(spot_2), clear(spot_3), clear(spot_4)]
goal: [on(long1, spot_1), on(square1, long1), on(tall1, square1), on(small1, tall1), on(long2, spot_2),
       on(square2, long2), on(tall2, square2), on(small2, tall2), on(long3, spot_3),
       on(square3, long3), on(tall3, square3), on(small3, tall3), on(long4, spot_4),
       on(square4, long4), on(tall4, square4), on(small4, tall4), pressed(square1), pressed(tall1),
       pressed(small1), pressed(square2), pressed(tall2), pressed(small2), pressed(square3),
       pressed(tall3), pressed(small3), pressed(square4), pressed(tall4), pressed(small4)]

# The Simbody scene (btforge/sim/scene_config.hpp, docs/file-formats.md "The physics: section").
physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}     # a 2x2 Duplo brick, studs excluded
  table: {height: 0.0}
  contact: {stiffness: 1.0e4, damping_ratio: 2.0, friction: 0.5, transition_velocity: 0.01, damping_depth: 1.0e-7}
  gripper: {mass: 0.3, stiffness: 3000, speed: 0.25, release_height: 0.0, press_force: 3.0}   # carry_height derived
  integrator: {method: cpodes, accuracy: 1.0e-3, fast_step: 0.002}
  tolerances: {xy: 0.001, z: 0.001, yaw_deg: 2, reach: 0.0005}
  bricks:
    long1: {start: [-0.1693, -0.0600, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    square1: {start: [-0.1752, -0.1274, 0]}
    tall1: {start: [-0.1274, -0.1752, 0], size: [0.0318, 0.0318, 0.0384], mass: 0.012}
    small1: {start: [-0.0600, -0.1693, 0], size: [0.0159, 0.0159, 0.0192], mass: 0.0015}
    long2: {start: [0.0600, -0.1693, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    square2: {start: [0.1274, -0.1752, 0]}
    tall2: {start: [0.1752, -0.1274, 0], size: [0.0318, 0.0318, 0.0384], mass: 0.012}
    small2: {start: [0.1693, -0.0600, 0], size: [0.0159, 0.0159, 0.0192], mass: 0.0015}
    long3: {start: [0.1693, 0.0600, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    square3: {start: [0.1752, 0.1274, 0]}
    tall3: {start: [0.1274, 0.1752, 0], size: [0.0318, 0.0318, 0.0384], mass: 0.012}
    small3: {start: [0.0600, 0.1693, 0], size: [0.0159, 0.0159, 0.0192], mass: 0.0015}
    long4: {start: [-0.0600, 0.1693, 0], size: [0.0636, 0.0318, 0.0192], mass: 0.012}
    square4: {start: [-0.1274, 0.1752, 0]}
    tall4: {start: [-0.1752, 0.1274, 0], size: [0.0318, 0.0318, 0.0384], mass: 0.012}
    small4: {start: [-0.1693, 0.0600, 0], size: [0.0159, 0.0159, 0.0192], mass: 0.0015}
  places:
    table: {kind: table}
    spot_1: {kind: spot, at: [-0.100, -0.100, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_2: {kind: spot, at: [0.100, -0.100, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_3: {kind: spot, at: [0.100, 0.100, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
    spot_4: {kind: spot, at: [-0.100, 0.100, 0], tolerance: 0.005, yaw_tolerance_deg: 10}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
