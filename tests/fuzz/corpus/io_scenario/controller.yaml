robot: {model: single_integrator, single_integrator: {max_axis_speed: 1.5}, initial: [1, 2, 0.5]}
user: {initial: {x: 0, y: 0, theta: 1 rad}, follower: {gain: 2}, detection: {use_sector: true}}
controller:
  max_speed: 0.8
  obstacle_mode: folded
  fov: {width: 60 deg, bearing: 3.0}
  solver: {max_iterations: 50, warm_start: false}
specification: {barrier: {policy: lindemann, eta: 6}}
sim: {period: 0.05, seed: 4000000000}
