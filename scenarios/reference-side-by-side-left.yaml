# Side-by-side companion (method.md section 6): the user walks beside the robot, on its
# left (north of it), and the FOV sector is centred there (bearing 90 deg in the robot frame).
# The robot starts facing east, the way it guides (the omnidirectional base never turns on
# its own), so "beside" is beside in the walking direction. docs/reference-scenario.md.
extends: reference.yaml
description: the reference with the user beside the robot, on its left (bearing 90 deg)
world:
  places:
    ChargePose: {theta: 0 deg}   # x, y from the reference (maps merge key by key)
user:
  follower:
    slot_bearing: 90 deg
controller:
  fov:
    bearing: 90 deg
