pedestrians:
  scripted:
    - waypoints: [[0, 0], [10, 0, 0.5], {x: 10, y: 4, speed: 1}]
      speed: 2
      at_end: continue
    - {position: [5, 5], velocity: [0, -1], start_time: 2, end_time: 9}
  tracks:
    - {file: t.txt, offset: [1, 2], rotation: 90 deg, window_start: 1, max_people: 3}
