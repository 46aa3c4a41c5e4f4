# Target system description (seed 002, section V) of our two-armed robot: two Franka Panda arms
# (7 DoF each) with parallel grippers on fixed bases at the table's front edge, one fixed camera
# over the table, a loudspeaker and a status display.  Everything the mapping of a macro operator
# to a Flexible Program needs to know about the robot is here: structure, EO mapping table,
# tree-manipulation rules, declared parallelisms and resources.  Coordinates: metres, table frame.
name: dual-panda
description: two fixed Franka Panda arms with grippers, a fixed camera, speaker and display
structure: hierarchical            # Flexible Programs: task trees with seats, candidates, groups
robot: dual-panda                  # kb/robots description the PyBullet world is built from
mobile: false

# physical components = resources (IV.C); exclusive ones must be allocated before use
components:
  left_arm:   {type: arm, dof: 7}
  right_arm:  {type: arm, dof: 7}
  left_hand:  {type: hand, dof: 1}
  right_hand: {type: hand, dof: 1}
  camera:     {type: camera, exclusive: false}     # fixed: serves both arms at once
  speaker:    {type: speaker, exclusive: false}
  display:    {type: display, exclusive: false}

# the robot's manipulators, and which one does what each demonstrating hand did
manipulators:
  left:  {arm: left_arm, hand: left_hand}
  right: {arm: right_arm, hand: right_hand}
hands: {left: left, right: right}

# demonstration (table) frame -> robot frame: a translation and a rotation about z
frame: {translation: [0.0, 0.10, 0.0], yaw: 0.0}

# leaf commands: the components they use ($arm/$hand: those of the node's manipulator) and
# durations in seconds for the symbolic robot (per_metre: extra seconds per metre of path)
commands:
  move_arm:   {uses: [$arm], duration: 0.4, per_metre: 2.5}
  open_hand:  {uses: [$hand], duration: 0.3}
  close_hand: {uses: [$hand], duration: 0.4}
  localise:   {uses: [camera], duration: 0.5}
  say:        {uses: [speaker], duration: 1.0}
  display:    {uses: [display], duration: 0.1}
  allocate:   {duration: 0.02}
  release:    {duration: 0.02}
  locking:    {duration: 0.01}
  stop:       {duration: 0.2}
  wait:       {duration: 0.5}

# EO mapping table (IV.B): each elementary operator to a leaf or a subtree
mapping:
  elementary:
    linear_move:   {command: move_arm, params: {motion: linear}}
    circular_move: {command: move_arm, params: {motion: circular}}
    grasp:         {command: close_hand}
    release:       {command: open_hand}
    pour:
      subtree:
        - {command: move_arm, params: {motion: tilt}}
        - {command: wait}
        - {command: move_arm, params: {motion: untilt}}
    tool_use:      {command: move_arm, params: {motion: tool}}
    device:        {command: move_arm, params: {motion: push}}
  # segments of a segment list carry no EOs: a generic pick and place
  segment:
    subtree:
      - {kind: approach, command: move_arm, params: {motion: free, goal: $object}}
      - {kind: grasp, command: close_hand}
      - {kind: transport, command: move_arm, params: {motion: free, goal: $target}}
      - {kind: release, command: open_hand}
  grasps: {default: pinch, power: wrap, precision: pinch}

# tree-manipulation rules (IV.C), files kb/program_rules/<name>.lp
rules:
  - localise_before_grasp
  - open_hand_before_grasp
  - exception_handling
  - resource_allocation
  - drop_idle_moves
  - speech_comments
  - display_output
settings:
  speech_for: [task, segment]
  display_for: [task, segment, pick, place]
  min_move_mm: 5

# declared parallelisms (IV.D): a node of `kind` may run beside `with` (a kind, any, or topic: the
# node it comments), when their exclusive resources are disjoint and no precedence binds them
parallelisms:
  - {kind: say, with: topic}
  - {kind: display, with: topic}
  - {kind: close_hand, with: any}
  - {kind: segment, with: segment}     # two pick-and-place operations on the two arms
  - {kind: segment, with: branch}
  - {kind: branch, with: branch}
