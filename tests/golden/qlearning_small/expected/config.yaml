name: qlearning_small
title: 'Golden: obstacle-avoidance Q-learning, 2 learning rates x 2 robots x 3 short
  trials'
source: 001_35fba935060f4212.txt, section 4.5 (a miniature of experiments/table2_learning_rate.yaml)
task: q_avoid
seed: 77
replicates: 2
profile: paper
grid:
  alpha:
  - 0.5
  - 1.0
params:
  learn: avoid
  arena: simple
  home: home_centre
  gamma: 0.7
  policy: greedy
  n_trials: 3
  goal: line
  timeout_s: 6
  stall_s: 2.0
file: /work/main/tests/golden/qlearning_small/experiment.yaml
resolved_params:
- arena: simple
  home: home_centre
  coordinator: subsumption
  timeout_s: 6.0
  dt_s: 0.004166666666666667
  control_period_s: 0.1
  log_period_s: 0.2
  pose_jitter_xy_m: 0.01
  pose_jitter_yaw_rad: 0.035
  us_noise_cm: 1.0
  us_rays: 7
  us_cone_rad: 0.5235987755982988
  us_min_range_cm: 6.0
  light_noise: 2.0
  light_cos_power: 1.0
  cruise_speed: 0.5
  avoid_speed: 0.2
  avoid_turn: 0.4
  seek_turn_gain: 0.4
  wander_turn_max: 0.2
  wander_period_s: 1.0
  us_near_cm: 30.0
  us_very_near_cm: 15.0
  light_near: 230.0
  light_stop: 700.0
  gain_avoid: 1.0
  gain_seek: 0.7
  gain_wander: 0.3
  noise_persistence_s: 4.0
  schema_turn_gain: 0.4
  sharp_turn_rad_s: 2.0
  learn: avoid
  n_trials: 3
  goal: line
  goal_distance_m: 0.75
  stall_s: 2.0
  stall_m: 0.02
  iteration_s: 0.5
  scope: layer
  lower_layers: hierarchy
  light_very_near: 330.0
  alpha: 0.5
  gamma: 0.7
  q_init: 0.0
  policy: greedy
  epsilon: 0.1
  softmax_beta: 1.0
  avoid_actions:
  - name: forward
    v: 0.4
    omega: 0.0
  - name: turn_left
    v: 0.15
    omega: 0.3
  - name: turn_right
    v: 0.15
    omega: -0.3
  - name: back_left
    v: -0.2
    omega: 0.3
  - name: back_right
    v: -0.2
    omega: -0.3
  search_actions:
  - name: forward
    v: 0.4
    omega: 0.0
  - name: forward_left
    v: 0.3
    omega: 0.15
  - name: forward_right
    v: 0.3
    omega: -0.15
  - name: spin_left
    v: 0.0
    omega: 0.25
  - name: spin_right
    v: 0.0
    omega: -0.25
- arena: simple
  home: home_centre
  coordinator: subsumption
  timeout_s: 6.0
  dt_s: 0.004166666666666667
  control_period_s: 0.1
  log_period_s: 0.2
  pose_jitter_xy_m: 0.01
  pose_jitter_yaw_rad: 0.035
  us_noise_cm: 1.0
  us_rays: 7
  us_cone_rad: 0.5235987755982988
  us_min_range_cm: 6.0
  light_noise: 2.0
  light_cos_power: 1.0
  cruise_speed: 0.5
  avoid_speed: 0.2
  avoid_turn: 0.4
  seek_turn_gain: 0.4
  wander_turn_max: 0.2
  wander_period_s: 1.0
  us_near_cm: 30.0
  us_very_near_cm: 15.0
  light_near: 230.0
  light_stop: 700.0
  gain_avoid: 1.0
  gain_seek: 0.7
  gain_wander: 0.3
  noise_persistence_s: 4.0
  schema_turn_gain: 0.4
  sharp_turn_rad_s: 2.0
  learn: avoid
  n_trials: 3
  goal: line
  goal_distance_m: 0.75
  stall_s: 2.0
  stall_m: 0.02
  iteration_s: 0.5
  scope: layer
  lower_layers: hierarchy
  light_very_near: 330.0
  alpha: 1.0
  gamma: 0.7
  q_init: 0.0
  policy: greedy
  epsilon: 0.1
  softmax_beta: 1.0
  avoid_actions:
  - name: forward
    v: 0.4
    omega: 0.0
  - name: turn_left
    v: 0.15
    omega: 0.3
  - name: turn_right
    v: 0.15
    omega: -0.3
  - name: back_left
    v: -0.2
    omega: 0.3
  - name: back_right
    v: -0.2
    omega: -0.3
  search_actions:
  - name: forward
    v: 0.4
    omega: 0.0
  - name: forward_left
    v: 0.3
    omega: 0.15
  - name: forward_right
    v: 0.3
    omega: -0.15
  - name: spin_left
    v: 0.0
    omega: 0.25
  - name: spin_right
    v: 0.0
    omega: -0.25
