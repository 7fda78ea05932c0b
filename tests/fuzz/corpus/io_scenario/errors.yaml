world:
  polygons: [[[0, 0], [2, 0], [1, 0.2], [1, 2]]]
  places: {A: &p [1, 2], B: *p}
controller: {max_sped: 1}
