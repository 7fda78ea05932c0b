# The smallest scenario: every field has a default (docs/scenario.md lists them). An empty
# hall-less world, an omni3 robot at the origin, the user in its slot 1.2 m behind, no
# pedestrians, no specification, 30 s at 0.02 s.
name: minimal
