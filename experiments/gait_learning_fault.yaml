name: gait_learning_fault
title: "Hexapod gait Q-learning with a malfunctioning leg (our study of the fault tolerance thesis 5.5 / 5.7 asserts without an experiment)"
source: "003_0efb416e21d204ad.txt, section 5.5 (s' differs from a when a leg malfunctions) and section 5.7"
description: >
  OUR study, not the thesis's (the thesis asserts fault tolerance in secs. 5.5 and 5.7 but shows no experiment):
  the same learning with no fault and with one disabled (limp) leg; does the learned greedy gait still walk in +x,
  and how close does it come to pi* of the faulty model (value iteration on its cached transitions)?
task: gait_learning
seed: 2014
replicates: 6              # 6 healthy and 6 faulty learning runs (6: the fewest with a 95 % interval of the median), each walked beside random feasible controls
grid:
  faults: [[], [2]]        # leg 2: a middle leg (the thesis does not say which leg failed)
params:
  iterations: 150000
  selection: egreedy_0.2   # ASSUMPTION: the thesis does not name the selection used with the fault
  reward: fuzzy_lambda
  alpha: 0.5               # ASSUMPTION (as hexapod_gait_learning.yaml)
  gamma: 0.8               # ASSUMPTION (as hexapod_gait_learning.yaml)
  rollout_steps: 60
  control_walks: 4         # 4 x 6 units = 24 control walks per condition
  checkpoint_every: 5000
quick:
  replicates: 1
  params: {iterations: 60, rollout_steps: 8, control_walks: 1}   # smoke sizes: each new (s, a) pair is a PyBullet move
