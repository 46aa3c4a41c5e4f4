# Seed 000, Fig. 15 and section 4.1, recipe 2: "Heat oil in a frying pan over high heat, and fry pork".
# The stove stands behind the work space; its switch is part of the stove.
name: paper-fry
robot: dual-panda
places:
  left_storage:  {center: [-0.45, 0.40], size: [0.30, 0.40]}
  work_space:    {center: [0.00, 0.30], size: [0.40, 0.25]}
  stove:         {center: [0.00, 0.58], size: [0.35, 0.25]}
  right_storage: {center: [0.45, 0.40], size: [0.30, 0.40]}
objects:
  stove_burner:  {type: Stove, place: stove, state: ["off"], at: [0.00, 0.58]}
  frying_pan:    {type: FryingPan, place: left_storage, at: [-0.45, 0.32]}
  oil:           {type: Oil, place: oil_cup, state: [raw]}
  oil_cup:       {type: Cup, place: left_storage, at: [-0.42, 0.54]}
  pork:          {type: Pork, place: plate, state: [raw]}
  plate:         {type: Plate, place: right_storage, at: [0.45, 0.54]}
  spatula:       {type: Spatula, place: right_storage, state: [clean], at: [0.42, 0.30]}
