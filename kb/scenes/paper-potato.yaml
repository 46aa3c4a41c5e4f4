# Seed 000, Fig. 15 and section 4.1, recipe 1: "Cut a potato into half, and pour it into a bowl".
# Every object starts in the left or the right storage space; the work space lies between them.
name: paper-potato
robot: dual-panda
places:
  left_storage:  {center: [-0.45, 0.40], size: [0.30, 0.40]}
  work_space:    {center: [0.00, 0.40], size: [0.40, 0.40]}
  right_storage: {center: [0.45, 0.40], size: [0.30, 0.40]}
objects:
  cutting_board: {type: CuttingBoard, place: left_storage, at: [-0.45, 0.30]}
  potato:        {type: Potato, place: left_storage, state: [whole], at: [-0.45, 0.52]}
  knife:         {type: Knife, place: right_storage, state: [clean], at: [0.42, 0.30]}
  bowl:          {type: Bowl, place: right_storage, at: [0.45, 0.52]}
