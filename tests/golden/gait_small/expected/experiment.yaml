name: gait_small
title: "Golden check: hexapod gait Q-learning in small (random and epsilon-greedy 0.2, 200 iterations)"
source: "003_0efb416e21d204ad.txt, chapter 5"
task: gait_learning
seed: 2013
replicates: 2
grid:
  selection: [random, egreedy_0.2]
params:
  iterations: 200
  reward: fuzzy_lambda
  rollout_steps: 12
  precompute: lazy
  control_walks: 2
