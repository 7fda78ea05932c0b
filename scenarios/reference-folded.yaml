# The reference scenario with the obstacles and people folded into the STL barrier as
# always-terms of its smooth minimum (the paper's formulation, controller.obstacle_mode:
# folded, cbf/folded_safety.hpp), instead of separate hard rows. Safety is then only as hard
# as the STL row, which has a slack. Format: docs/scenario.md.
extends: reference.yaml
description: the reference with folded (soft) obstacle and people terms
controller:
  obstacle_mode: folded
