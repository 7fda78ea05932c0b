# The reference scenario compiled with plain Lindemann & Dimarogonas ramps (fixed target
# times, ramps from each task's activation, switch-off at the target) instead of the
# project's anytime ramps. Format: docs/scenario.md.
extends: reference.yaml
description: the reference with the lindemann barrier policy
specification:
  barrier:
    policy: lindemann
