# Seed 002, VI.B (and seed 001, VI): laying the table with a plate, a saucer and a cup.  The
# demonstrations (kb.demonstration.demonstrate_table_setting) take every object from the storage
# and lay the plate and the saucer at the setting, the cup onto the saucer.  The storage lies near
# the robot in the middle of the table, so that the right arm alone (the one-armed "panda" target)
# reaches all of it and the left arm the plate; the setting lies behind it, nearer the cameras, so
# that an arm carrying something from the storage does not hide the setting from them.  The saucer is a small plate (the ontology has no Saucer class):
# its geometry is given here, on top of kb/props.yaml's Plate entry.  Its base is 14 mm thick, so that the
# cup standing on it rests more than 10 mm above the saucer's origin: executor.effects.in_container would
# otherwise count the saucer as inside the cup (the saucer's origin within the cup's wall and bottom band).
# The cup is grasped from above only (its side grasps in kb/props.yaml are for pouring): with a side grasp
# the horizontal hand finds no collision-free straight descent onto the saucer (issue 7).
name: table-setting
robot: dual-panda
places:
  storage: {center: [0.12, 0.25], size: [0.56, 0.14]}
  setting: {center: [0.14, 0.51], size: [0.50, 0.16]}
objects:
  plate:  {type: Plate, place: storage, at: [0.00, 0.28]}
  saucer:
    type: Plate
    place: storage
    at: [0.20, 0.26]
    mass: 0.2
    parts:
      - {cylinder: [0.06, 0.014], at: [0.0, 0.0, 0.007], color: [0.85, 0.9, 1.0, 1]}
      - {ring: [0.06, 0.020, 0.007, 12], at: [0.0, 0.0, 0.010], color: [0.85, 0.9, 1.0, 1]}
      - {box: [0.045, 0.045, 0.004], at: [0.08, 0.0, 0.020], color: [0.9, 0.9, 0.9, 1]}
    marker: {id: 8, size: 0.032, at: [0.08, 0.0, 0.022]}
    support: {at: [0.0, 0.0], z: 0.014}
    inner_radius: 0.054
    grasps:
      - {at: [0.0, -0.057, 0.015], rpy: [180, 0, 0], priority: 2}
      - {at: [-0.057, 0.0, 0.015], rpy: [180, 0, 90], priority: 1}
  cup:
    type: Cup
    place: storage
    at: [0.33, 0.29]
    grasps:
      - {at: [0.0, 0.0, 0.05], rpy: [180, 0, 0], priority: 2}
      - {at: [0.0, 0.0, 0.05], rpy: [180, 0, 90], priority: 1}
