# The reference scenario without the field-of-view constraint: the same world, people,
# specification and guiding phase, but no FOV rows. The summary's fov.in_view_ratio over the
# guiding phase then shows how often the user leaves the view on its own, which is the
# constraint's measurable effect (docs/reference-scenario.md). Format: docs/scenario.md.
extends: reference.yaml
description: the reference without the FOV rows (fov.required is false; the ratio is measured)
controller:
  enable_fov: false
