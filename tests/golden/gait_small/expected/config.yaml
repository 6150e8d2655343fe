name: gait_small
title: 'Golden check: hexapod gait Q-learning in small (random and epsilon-greedy
  0.2, 200 iterations)'
source: 003_0efb416e21d204ad.txt, chapter 5
task: gait_learning
seed: 2013
replicates: 2
profile: paper
grid:
  selection:
  - random
  - egreedy_0.2
params:
  iterations: 200
  reward: fuzzy_lambda
  rollout_steps: 12
  precompute: lazy
  control_walks: 2
file: /work/main/tests/golden/gait_small/experiment.yaml
resolved_params:
- iterations: 200
  selection: random
  epsilon: 0.1
  softmax_beta: 5.0
  ucb_reward_bound: null
  reward: fuzzy_lambda
  alpha: 0.5
  gamma: 0.8
  faults: []
  reward_scales:
    forward_m: 0.03
    drift_m: 0.02
    tilt_rad: 0.15
    lambda_full: 0.15
    functional_floor: 0.001
  dt_s: 0.008333333333333333
  solver_iterations: 30
  settle_s: 1.0
  margin_s: 0.15
  drive: cosine
  rollout_steps: 12
  control_walks: 2
  log_every: 1
  precompute: lazy
- iterations: 200
  selection: egreedy_0.2
  epsilon: 0.1
  softmax_beta: 5.0
  ucb_reward_bound: null
  reward: fuzzy_lambda
  alpha: 0.5
  gamma: 0.8
  faults: []
  reward_scales:
    forward_m: 0.03
    drift_m: 0.02
    tilt_rad: 0.15
    lambda_full: 0.15
    functional_floor: 0.001
  dt_s: 0.008333333333333333
  solver_iterations: 30
  settle_s: 1.0
  margin_s: 0.15
  drive: cosine
  rollout_steps: 12
  control_walks: 2
  log_every: 1
  precompute: lazy
