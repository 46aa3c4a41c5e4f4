# The simulated body of the one-armed mobile robot (kb/targets/albert.yaml; seed 002, V and VI.B):
# one Franka Panda arm on a mobile platform that drives along the table's front edge.  It starts
# where dual-panda's right arm stands; a program's drive(to) leaves move the platform until the arm's
# base faces what it drives to (executor.program_sim).  Coordinates: metres, table frame.
# rail: the x range the platform's centre may stand at; speed: m/s; standoff: how far from the arm
# what it drives to then lies (an arm reaches badly right in front of its base).
name: albert
arms:
  right: {base: [0.40, -0.10, 0.0], model: franka_panda/panda.urdf, reach: 0.85}
# head: the stereo camera head on a mast beside the arm (45 cm to its right), looking past it at the
# table ahead of the platform
platform:
  rail: [-0.60, 0.60]
  speed: 0.3
  standoff: 0.55
  head: {eye: [0.45, -0.30, 1.40], target: [0.0, 0.50, 0.0]}
