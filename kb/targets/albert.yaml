# Target system description (seed 002, section V) of a one-armed mobile robot like the paper's
# AlbertII: a mobile platform, one 7-DoF arm, a 4-DoF hand and an active stereo camera head, with
# speech output and a display.  A TCP movement may need the base to move first: approaching an
# object or a place maps to a subtree that drives there, then moves the arm (IV.B).
name: albert
description: one-armed mobile robot (platform, 7-DoF arm, 4-DoF hand, stereo camera head)
structure: hierarchical
mobile: true
robot: albert                            # its simulated body: kb/robots/albert.yaml

components:
  platform: {type: platform, dof: 3}
  arm:      {type: arm, dof: 7}
  hand:     {type: hand, dof: 4}
  head:     {type: camera, dof: 2}       # an active camera head: one gaze at a time
  speaker:  {type: speaker, exclusive: false}
  display:  {type: display, exclusive: false}

manipulators:
  right: {arm: arm, hand: hand}
hands: {left: right, right: right}       # one arm does what both demonstrating hands did

frame: {translation: [0.0, 0.60, -0.72], yaw: 90.0}

commands:
  move_arm:   {uses: [$arm], duration: 0.5, per_metre: 3.0}
  open_hand:  {uses: [$hand], duration: 0.5}
  close_hand: {uses: [$hand], duration: 0.6}
  localise:   {uses: [head], duration: 0.8}
  drive:      {uses: [platform], duration: 2.0}
  say:        {uses: [speaker], duration: 1.0}
  display:    {uses: [display], duration: 0.1}
  allocate:   {duration: 0.02}
  release:    {duration: 0.02}
  locking:    {duration: 0.01}
  stop:       {duration: 0.3}
  wait:       {duration: 0.5}

mapping:
  elementary:
    linear_move:   {command: move_arm, params: {motion: linear}}
    circular_move: {command: move_arm, params: {motion: circular}}
    grasp:         {command: close_hand, params: {fingers: "4"}}
    release:       {command: open_hand}
    pour:
      subtree:
        - {command: move_arm, params: {motion: tilt}}
        - {command: wait}
        - {command: move_arm, params: {motion: untilt}}
    tool_use:      {command: move_arm, params: {motion: tool}}
    device:        {command: move_arm, params: {motion: push}}
  # prefixes for operator kinds (kind@parent): drive the platform to where the arm must go
  operators:
    approach@pick:  [{command: drive, params: {to: $object}}]
    approach@place: [{command: drive, params: {to: $target}}]
  segment:
    subtree:
      - {kind: approach, command: drive, params: {to: $object}}
      - {kind: approach, command: move_arm, params: {motion: free, goal: $object}}
      - {kind: grasp, command: close_hand}
      - {kind: transport, command: drive, params: {to: $target}}
      - {kind: transport, command: move_arm, params: {motion: free, goal: $target}}
      - {kind: release, command: open_hand}
  grasps: {default: precision_grip, power: power_grip, precision: precision_grip}

rules:
  - localise_before_grasp
  - open_hand_before_grasp
  - drive_before_transport
  - safe_arm_before_drive
  - exception_handling
  - resource_allocation
  - drop_idle_moves
  - speech_comments
  - display_output
settings:
  speech_for: [task, segment, pick, place]
  display_for: [task, segment, pick, place, approach]
  min_move_mm: 5

parallelisms:
  - {kind: say, with: topic}
  - {kind: display, with: topic}
  - {kind: close_hand, with: any}
  - {kind: segment, with: segment}
