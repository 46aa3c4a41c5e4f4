# Physical properties of the props, one entry per ontology class (seed 000, 3.4 and 4.1).
# The executor builds every simulated body from this file and the scene; a scene may override any
# key for one object (e.g. `mass: 0.4` or `marker: {id: 7}` next to its type and place).
#
# Frames: metres; the object's frame has its origin at the centre of its bottom face, z up, x along
# its long axis (the handle of a pan or a knife points to -x).  Angles are degrees.
# parts:     collision/visual primitives: box [sx, sy, sz] | cylinder [r, h] | ellipsoid [ax, ay, az]
#            | ring [outer radius, height, wall thickness, segments] (the wall of a bowl, pan or cup),
#            each with `at` (centre) and `color` [r, g, b, a].
# marker:    ArUco marker (DICT_4X4_50) lying face up; `size` is the black square's edge,
#            `at` the centre of the marker's face in the object frame.
# grasps:    grasp poses of the gripper's grasp point in the object frame (`at`, `rpy`), with priorities;
#            the executor takes the highest priority whose IK solves without collision (seed 000, 3.4).
#            rpy [180, 0, 0] points the gripper down with the fingers closing along the object's y.
#            `opening`: how wide (m) the gripper opens to come down onto the pose (default 0.08, all).
# support:   where something put on this object goes (`at` in the object frame, top `z`).
# kind:      food | tool | container | appliance | liquid.
CuttingBoard:
  kind: tool
  mass: 0.6
  friction: 0.5
  parts:
    - {box: [0.22, 0.16, 0.02], at: [0.0, 0.0, 0.01], color: [0.80, 0.62, 0.40, 1]}
    - {box: [0.10, 0.035, 0.045], at: [-0.16, 0.0, 0.0225], color: [0.55, 0.40, 0.25, 1]}
  marker: {id: 1, size: 0.04, at: [-0.072, 0.0, 0.02]}
  support: {at: [0.05, 0.0], z: 0.02}
  grasps:   # seed 000, 4.1: eight grasp poses for the cutting board, all on its handle
    - {at: [-0.16, 0.0, 0.032], rpy: [180, 0, 0], priority: 8}
    - {at: [-0.16, 0.0, 0.032], rpy: [180, 0, 180], priority: 7}
    - {at: [-0.14, 0.0, 0.032], rpy: [180, 0, 0], priority: 6}
    - {at: [-0.14, 0.0, 0.032], rpy: [180, 0, 180], priority: 5}
    - {at: [-0.18, 0.0, 0.032], rpy: [180, 0, 0], priority: 4}
    - {at: [-0.18, 0.0, 0.032], rpy: [180, 0, 180], priority: 3}
    - {at: [-0.125, 0.0, 0.032], rpy: [180, 0, 0], priority: 2}
    - {at: [-0.195, 0.0, 0.032], rpy: [180, 0, 180], priority: 1}
Knife:
  kind: tool
  mass: 0.15
  friction: 0.8
  parts:
    - {box: [0.12, 0.03, 0.045], at: [-0.06, 0.0, 0.0225], color: [0.15, 0.15, 0.15, 1]}
    - {box: [0.05, 0.05, 0.004], at: [-0.085, 0.0, 0.047], color: [0.9, 0.9, 0.9, 1]}
    - {box: [0.13, 0.004, 0.04], at: [0.065, 0.0, 0.0215], color: [0.75, 0.75, 0.80, 1]}
  marker: {id: 2, size: 0.035, at: [-0.085, 0.0, 0.049]}
  blade: {at: [0.065, 0.0, 0.0015], length: 0.13}
  grasps:   # seed 000, 4.1: one grasp pose for the knife
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 0], priority: 1}
Spatula:
  kind: tool
  mass: 0.12
  friction: 0.8
  parts:
    - {box: [0.14, 0.03, 0.045], at: [-0.07, 0.0, 0.0225], color: [0.20, 0.10, 0.05, 1]}
    - {box: [0.05, 0.05, 0.004], at: [-0.105, 0.0, 0.047], color: [0.9, 0.9, 0.9, 1]}
    - {box: [0.06, 0.015, 0.01], at: [0.03, 0.0, 0.005], color: [0.6, 0.6, 0.6, 1]}
    - {box: [0.07, 0.06, 0.004], at: [0.095, 0.0, 0.002], color: [0.6, 0.6, 0.6, 1]}
  marker: {id: 3, size: 0.035, at: [-0.105, 0.0, 0.049]}
  blade: {at: [0.095, 0.0, 0.0], length: 0.07}
  grasps:
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 0], priority: 4}
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 180], priority: 3}
    - {at: [-0.05, 0.0, 0.03], rpy: [180, 0, 0], priority: 2}
    - {at: [-0.05, 0.0, 0.03], rpy: [180, 0, 180], priority: 1}
Peeler:
  kind: tool
  mass: 0.08
  friction: 0.8
  parts:
    - {box: [0.11, 0.025, 0.03], at: [-0.055, 0.0, 0.015], color: [0.15, 0.45, 0.25, 1]}
    - {box: [0.05, 0.05, 0.004], at: [-0.075, 0.0, 0.032], color: [0.9, 0.9, 0.9, 1]}
    - {box: [0.05, 0.035, 0.004], at: [0.025, 0.0, 0.002], color: [0.75, 0.75, 0.80, 1]}
  marker: {id: 31, size: 0.035, at: [-0.075, 0.0, 0.034]}
  blade: {at: [0.05, 0.0, 0.0], length: 0.05}   # the blade's front edge, which runs along the food
  grasps:
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 0], priority: 2}
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 180], priority: 1}
Bowl:
  kind: container
  mass: 0.3
  friction: 0.6
  parts:
    - {cylinder: [0.08, 0.008], at: [0.0, 0.0, 0.004], color: [0.85, 0.85, 0.95, 1]}
    - {ring: [0.08, 0.07, 0.006, 12], at: [0.0, 0.0, 0.035], color: [0.85, 0.85, 0.95, 1]}
    - {box: [0.05, 0.05, 0.004], at: [0.1, 0.0, 0.068], color: [0.9, 0.9, 0.9, 1]}
  marker: {id: 4, size: 0.035, at: [0.1, 0.0, 0.07]}
  support: {at: [0.0, 0.0], z: 0.008}
  inner_radius: 0.074
  # on the wall, fingers across it (one inside, one outside), opened 4 cm: the inner finger comes down
  # 1.7 cm inside the wall, clear of an egg or a potato lying in the bowl
  grasps:
    - {at: [0.0, -0.077, 0.05], rpy: [180, 0, 0], priority: 5, opening: 0.04}
    - {at: [-0.077, 0.0, 0.05], rpy: [180, 0, 90], priority: 4, opening: 0.04}
    - {at: [0.0, 0.077, 0.05], rpy: [180, 0, 180], priority: 3, opening: 0.04}
    - {at: [-0.0545, -0.0545, 0.05], rpy: [180, 0, 45], priority: 2, opening: 0.04}
    - {at: [-0.0545, 0.0545, 0.05], rpy: [180, 0, 135], priority: 1, opening: 0.04}
Plate:
  kind: container
  mass: 0.4
  friction: 0.6
  parts:
    - {cylinder: [0.09, 0.012], at: [0.0, 0.0, 0.006], color: [0.95, 0.95, 0.95, 1]}
    - {ring: [0.09, 0.02, 0.008, 12], at: [0.0, 0.0, 0.01], color: [0.95, 0.95, 0.95, 1]}
    - {box: [0.05, 0.05, 0.004], at: [0.11, 0.0, 0.018], color: [0.9, 0.9, 0.9, 1]}
  marker: {id: 5, size: 0.035, at: [0.11, 0.0, 0.02]}
  support: {at: [0.0, 0.0], z: 0.012}
  inner_radius: 0.082
  grasps:
    - {at: [0.0, -0.086, 0.016], rpy: [180, 0, 0], priority: 2, opening: 0.04}
    - {at: [-0.086, 0.0, 0.016], rpy: [180, 0, 90], priority: 1, opening: 0.04}
FryingPan:
  kind: container
  mass: 0.8
  friction: 0.6
  parts:
    - {cylinder: [0.10, 0.006], at: [0.0, 0.0, 0.003], color: [0.2, 0.2, 0.2, 1]}
    - {ring: [0.10, 0.035, 0.006, 12], at: [0.0, 0.0, 0.0175], color: [0.2, 0.2, 0.2, 1]}
    - {box: [0.12, 0.03, 0.025], at: [-0.16, 0.0, 0.03], color: [0.1, 0.05, 0.0, 1]}
    - {box: [0.05, 0.05, 0.004], at: [0.125, 0.0, 0.033], color: [0.9, 0.9, 0.9, 1]}
  marker: {id: 6, size: 0.035, at: [0.125, 0.0, 0.035]}
  support: {at: [0.0, 0.0], z: 0.006}
  inner_radius: 0.094
  grasps:   # on the handle
    - {at: [-0.16, 0.0, 0.03], rpy: [180, 0, 0], priority: 6}
    - {at: [-0.16, 0.0, 0.03], rpy: [180, 0, 180], priority: 5}
    - {at: [-0.185, 0.0, 0.03], rpy: [180, 0, 0], priority: 4}
    - {at: [-0.185, 0.0, 0.03], rpy: [180, 0, 180], priority: 3}
    - {at: [-0.135, 0.0, 0.03], rpy: [180, 0, 0], priority: 2}
    - {at: [-0.135, 0.0, 0.03], rpy: [180, 0, 180], priority: 1}
Cup:
  kind: container
  mass: 0.15
  friction: 0.7
  parts:
    - {cylinder: [0.032, 0.006], at: [0.0, 0.0, 0.003], color: [0.9, 0.8, 0.3, 1]}
    - {ring: [0.032, 0.08, 0.004, 12], at: [0.0, 0.0, 0.04], color: [0.9, 0.8, 0.3, 1]}
    - {box: [0.045, 0.045, 0.004], at: [0.052, 0.0, 0.078], color: [0.9, 0.9, 0.9, 1]}
  marker: {id: 7, size: 0.032, at: [0.052, 0.0, 0.08]}
  support: {at: [0.0, 0.0], z: 0.006}
  inner_radius: 0.028
  spout: [0.032, 0.0, 0.08]
  grasps: &pouring_grasps   # side grasps first: the wrist's roll then tilts the cup to pour (seed 000, 4.2: Pour)
    - {at: [0.0, 0.0, 0.045], rpy: [0, 90, 0], priority: 6}
    - {at: [0.0, 0.0, 0.045], rpy: [0, 90, 90], priority: 5}
    - {at: [0.0, 0.0, 0.045], rpy: [0, 90, -90], priority: 4}
    - {at: [0.0, 0.0, 0.045], rpy: [0, 90, 180], priority: 3}
    # from the top, the fingertips pinching the wall near the rim: the palm then stands clear of the
    # mouth, so a pour from this grasp is not dammed by the hand
    - {at: [0.0, 0.0, 0.065], rpy: [180, 0, 0], priority: 2}
    - {at: [0.0, 0.0, 0.065], rpy: [180, 0, 180], priority: 1}
Stove:
  kind: appliance
  fixed: true
  mass: 0.0
  friction: 0.6
  parts:
    - {box: [0.30, 0.22, 0.03], at: [0.0, 0.0, 0.015], color: [0.3, 0.3, 0.35, 1]}
    - {cylinder: [0.09, 0.004], at: [0.0, 0.02, 0.032], color: [0.45, 0.1, 0.1, 1]}
  switch: {box: [0.03, 0.03, 0.015], at: [0.12, -0.08, 0.0375], color: [0.9, 0.2, 0.2, 1]}
  marker: {id: 8, size: 0.035, at: [-0.12, -0.08, 0.0301]}
  support: {at: [0.0, 0.02], z: 0.034}
  heat: {low: 120.0, medium: 180.0, high: 240.0}
Potato:
  kind: food
  mass: 0.15
  friction: 0.6
  parts:
    - {ellipsoid: [0.04, 0.028, 0.025], at: [0.0, 0.0, 0.025], color: [0.80, 0.65, 0.35, 1]}
  cut: {axis: x, gap: 0.012}
  grasps:
    - {at: [0.0, 0.0, 0.025], rpy: [180, 0, 0], priority: 2}
    - {at: [0.0, 0.0, 0.025], rpy: [180, 0, 180], priority: 1}
Pork:
  kind: food
  mass: 0.1
  friction: 0.8
  parts:
    - {box: [0.06, 0.045, 0.035], at: [0.0, 0.0, 0.0175], color: [0.90, 0.55, 0.55, 1]}
  cut: {axis: x, gap: 0.012}
  fry: {done: 3.0}   # seconds of frying on the compressed kitchen clock
  grasps:
    - {at: [0.0, 0.0, 0.02], rpy: [180, 0, 0], priority: 2}
    - {at: [0.0, 0.0, 0.02], rpy: [180, 0, 180], priority: 1}
Bread:   # a thick slice, flat on top: what is spread on it stays there
  kind: food
  mass: 0.05
  friction: 0.8
  parts:
    - {box: [0.10, 0.07, 0.025], at: [0.0, 0.0, 0.0125], color: [0.90, 0.75, 0.50, 1]}
  cut: {axis: x, gap: 0.012}
  grasps:
    - {at: [0.0, 0.0, 0.016], rpy: [180, 0, 0], priority: 2}
    - {at: [0.0, 0.0, 0.016], rpy: [180, 0, 180], priority: 1}
Butter:   # a pat; opened 5 cm, the fingers come down 1 cm beside it, clear of the bread it lies by
  kind: food
  mass: 0.03
  friction: 0.9
  parts:
    - {box: [0.04, 0.03, 0.016], at: [0.0, 0.0, 0.008], color: [0.98, 0.92, 0.55, 1]}
  grasps:
    - {at: [0.0, 0.0, 0.010], rpy: [180, 0, 0], priority: 2, opening: 0.05}
    - {at: [0.0, 0.0, 0.010], rpy: [180, 0, 180], priority: 1, opening: 0.05}
Dough:   # a ball pressed flat underneath
  kind: food
  mass: 0.2
  friction: 0.9
  parts:
    - {ellipsoid: [0.045, 0.035, 0.03], at: [0.0, 0.0, 0.02], color: [0.95, 0.90, 0.75, 1]}
  cut: {axis: x, gap: 0.012}
  grasps:
    - {at: [0.0, 0.0, 0.025], rpy: [180, 0, 0], priority: 2}
    - {at: [0.0, 0.0, 0.025], rpy: [180, 0, 180], priority: 1}
Oil:
  kind: liquid
  mass: 0.004
  friction: 0.05
  particles: {count: 6, radius: 0.008}
  parts:
    - {ellipsoid: [0.008, 0.008, 0.008], at: [0.0, 0.0, 0.008], color: [0.95, 0.85, 0.1, 1]}
_food:
  kind: food
  mass: 0.1
  friction: 0.6
  parts:
    - {ellipsoid: [0.03, 0.025, 0.025], at: [0.0, 0.0, 0.025], color: [0.7, 0.5, 0.3, 1]}
  cut: {axis: x, gap: 0.012}
  grasps:
    - {at: [0.0, 0.0, 0.025], rpy: [180, 0, 0], priority: 1}
_tool:   # a class with no entry of its own and none of its superclasses (a whisk, a spoon)
  kind: tool
  mass: 0.12
  friction: 0.8
  parts:
    - {box: [0.14, 0.03, 0.045], at: [-0.07, 0.0, 0.0225], color: [0.3, 0.3, 0.3, 1]}
    - {box: [0.05, 0.05, 0.004], at: [-0.105, 0.0, 0.047], color: [0.9, 0.9, 0.9, 1]}
    - {box: [0.06, 0.02, 0.01], at: [0.03, 0.0, 0.005], color: [0.6, 0.6, 0.6, 1]}
  marker: {id: 20, size: 0.035, at: [-0.105, 0.0, 0.049]}
  grasps:
    - {at: [-0.03, 0.0, 0.03], rpy: [180, 0, 0], priority: 1}
_container:   # a container class with no entry of its own and none of its superclasses (a carton)
  kind: container
  mass: 0.2
  friction: 0.7
  parts:
    - {cylinder: [0.032, 0.006], at: [0.0, 0.0, 0.003], color: [0.6, 0.7, 0.9, 1]}
    - {ring: [0.032, 0.08, 0.004, 12], at: [0.0, 0.0, 0.04], color: [0.6, 0.7, 0.9, 1]}
    - {box: [0.045, 0.045, 0.004], at: [0.052, 0.0, 0.078], color: [0.9, 0.9, 0.9, 1]}
  marker: {id: 30, size: 0.032, at: [0.052, 0.0, 0.08]}
  support: {at: [0.0, 0.0], z: 0.006}
  inner_radius: 0.028
  spout: [0.032, 0.0, 0.08]
  grasps: *pouring_grasps   # a cup's body: it is held and poured as a cup is
