# Two Franka Panda arms on fixed bases at the table's front edge (seed 000, Fig. 15: a dual-arm
# robot between a left and a right storage space).  Coordinates: metres, table frame.
# reach: how far from its base (in the table plane) an arm's hand gets; the planner gives an arm
# nothing to take or put down beyond it that the other arm reaches (kb.scene.out_of_reach).
name: dual-panda
arms:
  left:  {base: [-0.40, -0.10, 0.0], model: franka_panda/panda.urdf, reach: 0.85}
  right: {base: [0.40, -0.10, 0.0], model: franka_panda/panda.urdf, reach: 0.85}
