# Two Franka Panda arms on fixed bases at the table's front edge (seed 000, Fig. 15: a dual-arm
# robot between a left and a right storage space).  Coordinates: metres, table frame.
name: dual-panda
arms:
  left:  {base: [-0.40, -0.10, 0.0], model: franka_panda/panda.urdf, reach: 0.85}
  right: {base: [0.40, -0.10, 0.0], model: franka_panda/panda.urdf, reach: 0.85}
