name: gait_learning_fault
title: "Hexapod gait Q-learning with a malfunctioning leg (thesis 5.5 / 5.7 fault-tolerance claim)"
source: "003_0efb416e21d204ad.txt, section 5.5 (s' differs from a when a leg malfunctions) and section 5.7"
description: >
  The same learning with no fault and with one disabled (limp) leg; does the learned greedy gait still walk in +x?
task: gait_learning
seed: 2014
replicates: 3              # 3 healthy and 3 faulty learning runs, each walked beside random feasible controls
grid:
  faults: [[], [2]]        # leg 2: a middle leg (the thesis does not say which leg failed)
params:
  iterations: 150000
  selection: egreedy_0.2   # ASSUMPTION: the thesis does not name the selection used with the fault
  reward: fuzzy_lambda
  alpha: 0.5               # ASSUMPTION (as hexapod_gait_learning.yaml)
  gamma: 0.8               # ASSUMPTION (as hexapod_gait_learning.yaml)
  rollout_steps: 60
quick:
  replicates: 1
  params: {iterations: 60, rollout_steps: 8, control_walks: 1}   # smoke sizes: each new (s, a) pair is a PyBullet move
