name: seastar_small
title: 'Golden: sea-star FQL learning, hybrid vs competitive, 1 robot each x 3 short
  episodes'
source: 000_c9ea17c6a866ab49.txt, Conclusion (a miniature of experiments/seastar_learning.yaml)
task: seastar_nav
seed: 4242
replicates: 3
profile: paper
grid:
  coordinator:
  - hybrid
  - competitive
params:
  arena: cluttered
  home: home1
  light: static
  n_episodes: 3
  timeout_s: 6
  iteration_s: 1.2
file: /work/wt/i33/tests/golden/seastar_small/experiment.yaml
resolved_params:
- arena: cluttered
  home: home1
  light: static
  coordinator: hybrid
  k: 1
  learn: true
  n_episodes: 3
  timeout_s: 6.0
  iteration_s: 1.2
  samples_per_iteration: 4
  alpha: 0.2
  gamma: 0.9
  epsilon: 0.1
  q_init: 0.0
  trace_lambda: 0.0
  d_k: 300.0
  d_collide: 1000.0
  light_low: 300.0
  light_high: 800.0
  stop_on: light
  arrive_radius_m: 0.3
  stop_value: held
  credit: share
  ir_on: 24.0
  ir_full: 1024.0
  light_on: 160.0
  light_full: 1024.0
  stall_iterations: 4
  stall_min_m: 0.04
  escape_iterations: 3
  escape_forward: -1.0
  escape_turn: 1.0
  wander_when: idle
  wander_speed: 0.8
  wander_turn_max: 0.5
  wander_period_s: 4.0
  pose_jitter_xy_m: 0.02
  pose_jitter_yaw_rad: 0.05
  coverage_cell_m: 0.1
  dt_s: 0.004166666666666667
  oa_actions:
  - name: turn_right
    forward: -0.3
    lateral: 0.0
    turn: -1.0
  - name: little_turn_right
    forward: 0.4
    lateral: 0.0
    turn: -0.6
  - name: move_forward
    forward: 1.0
    lateral: 0.0
    turn: 0.0
  - name: little_turn_left
    forward: 0.4
    lateral: 0.0
    turn: 0.6
  - name: turn_left
    forward: -0.3
    lateral: 0.0
    turn: 1.0
  ts_actions:
  - name: move_forward
    forward: 1.0
    lateral: 0.0
    turn: 0.0
  - name: turn_right
    forward: 0.2
    lateral: 0.0
    turn: -1.0
  - name: little_turn_right
    forward: 0.7
    lateral: 0.0
    turn: -0.4
  - name: little_turn_left
    forward: 0.7
    lateral: 0.0
    turn: 0.4
  - name: turn_left
    forward: 0.2
    lateral: 0.0
    turn: 1.0
  - name: rotate_right
    forward: 0.0
    lateral: 0.0
    turn: -1.0
  - name: rotate_left
    forward: 0.0
    lateral: 0.0
    turn: 1.0
  - name: shift_right
    forward: 0.0
    lateral: -1.0
    turn: 0.0
  - name: shift_left
    forward: 0.0
    lateral: 1.0
    turn: 0.0
  - name: backward
    forward: -1.0
    lateral: 0.0
    turn: 0.0
- arena: cluttered
  home: home1
  light: static
  coordinator: competitive
  k: 1
  learn: true
  n_episodes: 3
  timeout_s: 6.0
  iteration_s: 1.2
  samples_per_iteration: 4
  alpha: 0.2
  gamma: 0.9
  epsilon: 0.1
  q_init: 0.0
  trace_lambda: 0.0
  d_k: 300.0
  d_collide: 1000.0
  light_low: 300.0
  light_high: 800.0
  stop_on: light
  arrive_radius_m: 0.3
  stop_value: held
  credit: share
  ir_on: 24.0
  ir_full: 1024.0
  light_on: 160.0
  light_full: 1024.0
  stall_iterations: 4
  stall_min_m: 0.04
  escape_iterations: 3
  escape_forward: -1.0
  escape_turn: 1.0
  wander_when: idle
  wander_speed: 0.8
  wander_turn_max: 0.5
  wander_period_s: 4.0
  pose_jitter_xy_m: 0.02
  pose_jitter_yaw_rad: 0.05
  coverage_cell_m: 0.1
  dt_s: 0.004166666666666667
  oa_actions:
  - name: turn_right
    forward: -0.3
    lateral: 0.0
    turn: -1.0
  - name: little_turn_right
    forward: 0.4
    lateral: 0.0
    turn: -0.6
  - name: move_forward
    forward: 1.0
    lateral: 0.0
    turn: 0.0
  - name: little_turn_left
    forward: 0.4
    lateral: 0.0
    turn: 0.6
  - name: turn_left
    forward: -0.3
    lateral: 0.0
    turn: 1.0
  ts_actions:
  - name: move_forward
    forward: 1.0
    lateral: 0.0
    turn: 0.0
  - name: turn_right
    forward: 0.2
    lateral: 0.0
    turn: -1.0
  - name: little_turn_right
    forward: 0.7
    lateral: 0.0
    turn: -0.4
  - name: little_turn_left
    forward: 0.7
    lateral: 0.0
    turn: 0.4
  - name: turn_left
    forward: 0.2
    lateral: 0.0
    turn: 1.0
  - name: rotate_right
    forward: 0.0
    lateral: 0.0
    turn: -1.0
  - name: rotate_left
    forward: 0.0
    lateral: 0.0
    turn: 1.0
  - name: shift_right
    forward: 0.0
    lateral: -1.0
    turn: 0.0
  - name: shift_left
    forward: 0.0
    lateral: 1.0
    turn: 0.0
  - name: backward
    forward: -1.0
    lateral: 0.0
    turn: 0.0
