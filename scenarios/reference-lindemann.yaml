# The reference scenario compiled with plain Lindemann & Dimarogonas ramps (fixed target
# times, the paper's exponential ramps from each task's activation, switch-off at the target)
# instead of the project's anytime linear ramps. Format: docs/scenario.md.
extends: reference.yaml
description: the reference with the lindemann barrier policy and exponential ramps
# A counter-example: it shows why the anytime policy is the default (docs/reference-scenario.md).
expect:
  outcome: fail
  reason: >-
    plain Lindemann ramps activate both reach tasks at t = 0 and pull in different directions,
    so HomePose and Platform2 are missed; the anytime policy's chained ramps meet them
specification:
  barrier:
    policy: lindemann
    ramp: exponential
