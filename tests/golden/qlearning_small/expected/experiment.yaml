name: qlearning_small
title: "Golden: obstacle-avoidance Q-learning, 2 learning rates x 2 robots x 3 short trials"
source: "001_35fba935060f4212.txt, section 4.5 (a miniature of experiments/table2_learning_rate.yaml)"
task: q_avoid
seed: 77
replicates: 2
grid:
  alpha: [0.5, 1.0]
params:
  learn: avoid
  arena: simple
  home: home_centre
  gamma: 0.7
  policy: greedy
  n_trials: 3
  goal: line
  timeout_s: 6              # short trials keep the whole run under 20 s
  stall_s: 2.0
