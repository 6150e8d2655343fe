name: walk_small
title: 'Golden: hexapod tripod and wave gaits walked on the legs, 4 replicates each,
  2 cycles'
source: 003_0efb416e21d204ad.txt, section 3.3 (a miniature of experiments/hexapod_gaits.yaml)
task: hexapod_walk
seed: 2013
replicates: 4
profile: paper
grid:
  gait:
  - tripod
  - wave
params:
  step_length_m: 0.08
  period_s: 2.0
  n_cycles: 2
  swing_height_m: 0.03
file: /work/main/tests/golden/walk_small/experiment.yaml
resolved_params:
- gait: tripod
  step_length_m: 0.08
  period_s: 2.0
  n_cycles: 2
  swing_height_m: 0.03
  faults: none
  settle_s: 0.5
  jitter_xy_m: 0.005
  jitter_yaw_rad: 0.035
  jitter_q_rad: 0.01
  dt_s: 0.004166666666666667
  log_period_s: 0.05
- gait: wave
  step_length_m: 0.08
  period_s: 2.0
  n_cycles: 2
  swing_height_m: 0.03
  faults: none
  settle_s: 0.5
  jitter_xy_m: 0.005
  jitter_yaw_rad: 0.035
  jitter_q_rad: 0.01
  dt_s: 0.004166666666666667
  log_period_s: 0.05
