# Target system description (seed 002, section V) of a one-armed configuration of our robot: the
# right Franka Panda arm of kb/robots/dual-panda.yaml alone (the PyBullet world uses it with one
# hand), with the fixed camera, speaker and display.  Two pick-and-place operations that the
# two-armed robot runs in parallel must be serialised here.
name: panda
description: one fixed Franka Panda arm with a gripper (the right arm of dual-panda), fixed camera
structure: hierarchical
robot: dual-panda
arms: 1                             # use only the first (right) arm of the robot description
mobile: false

components:
  right_arm:  {type: arm, dof: 7}
  right_hand: {type: hand, dof: 1}
  camera:     {type: camera, exclusive: false}
  speaker:    {type: speaker, exclusive: false}
  display:    {type: display, exclusive: false}

manipulators:
  right: {arm: right_arm, hand: right_hand}
hands: {left: right, right: right}

frame: {translation: [0.0, 0.10, 0.0], yaw: 0.0}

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
  segment:
    subtree:
      - {kind: approach, command: move_arm, params: {motion: free, goal: $object}}
      - {kind: grasp, command: close_hand}
      - {kind: transport, command: move_arm, params: {motion: free, goal: $target}}
      - {kind: release, command: open_hand}
  grasps: {default: pinch, power: wrap, precision: pinch}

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

parallelisms:
  - {kind: say, with: topic}
  - {kind: display, with: topic}
  - {kind: close_hand, with: any}
  - {kind: segment, with: segment}
  - {kind: segment, with: branch}
  - {kind: branch, with: branch}
