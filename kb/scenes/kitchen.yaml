# The default kitchen: the usual tools, containers and a pantry of ingredients, spread over both
# storage spaces, so that most simple recipes plan without writing a scene.  It is a scene for planning:
# its objects stand closer than their bodies allow, and the simulation refuses it (executor.world).
name: kitchen
robot: dual-panda
places:
  left_storage:  {center: [-0.50, 0.40], size: [0.30, 0.50]}
  work_space:    {center: [0.00, 0.30], size: [0.45, 0.25]}
  stove:         {center: [0.00, 0.60], size: [0.40, 0.20]}
  right_storage: {center: [0.50, 0.40], size: [0.30, 0.50]}
objects:
  stove_burner:  {type: Stove, place: stove, state: ["off"], at: [0.00, 0.60]}
  cutting_board: {type: CuttingBoard, place: left_storage, at: [-0.50, 0.22]}
  bowl:          {type: Bowl, place: right_storage, at: [0.50, 0.22]}
  mixing_bowl:   {type: Bowl, place: right_storage, at: [0.56, 0.32]}
  frying_pan:    {type: FryingPan, place: left_storage, at: [-0.50, 0.62]}
  pot:           {type: Pot, place: left_storage, at: [-0.56, 0.45]}
  plate:         {type: Plate, place: right_storage, at: [0.50, 0.62]}
  knife:         {type: Knife, place: right_storage, state: [clean], at: [0.44, 0.30]}
  peeler:        {type: Peeler, place: right_storage, state: [clean], at: [0.44, 0.40]}
  spatula:       {type: Spatula, place: right_storage, state: [clean], at: [0.44, 0.50]}
  spoon:         {type: Spoon, place: right_storage, state: [clean], at: [0.56, 0.50]}
  whisk:         {type: Whisk, place: right_storage, state: [clean], at: [0.56, 0.58]}
  oil_cup:       {type: Cup, place: left_storage, at: [-0.44, 0.30]}
  oil:           {type: Oil, place: oil_cup, state: [raw]}
  water_jug:     {type: Jug, place: left_storage, at: [-0.44, 0.40]}
  water:         {type: Water, place: water_jug, state: [raw]}
  salt_shaker:   {type: SaltShaker, place: left_storage, at: [-0.56, 0.30]}
  salt:          {type: Salt, place: salt_shaker, state: [raw]}
  pepper_shaker: {type: PepperShaker, place: left_storage, at: [-0.56, 0.36]}
  pepper:        {type: Pepper, place: pepper_shaker, state: [raw]}
  potato:        {type: Potato, place: left_storage, state: [whole], at: [-0.44, 0.52]}
  onion:         {type: Onion, place: left_storage, state: [whole], at: [-0.50, 0.52]}
  carrot:        {type: Carrot, place: left_storage, state: [whole], at: [-0.56, 0.52]}
  tomato:        {type: Tomato, place: right_storage, state: [whole], at: [0.44, 0.62]}
  egg:           {type: Egg, place: right_storage, state: [whole], at: [0.56, 0.62]}
  pork:          {type: Pork, place: right_storage, state: [raw], at: [0.50, 0.70]}
  garlic:        {type: Garlic, place: left_storage, state: [whole], at: [-0.44, 0.62]}
  cucumber:      {type: Cucumber, place: right_storage, state: [whole], at: [0.44, 0.70]}
  zucchini:      {type: Zucchini, place: left_storage, state: [whole], at: [-0.56, 0.62]}
  ladle:         {type: Ladle, place: right_storage, state: [clean], at: [0.56, 0.70]}
