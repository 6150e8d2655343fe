name: hexapod_gait_learning
title: "Hexapod gait Q-learning - Q-matrix filling (Figs. 5.12-5.16), learned gait (Fig. 5.17), Table 5.2"
source: "003_0efb416e21d204ad.txt, chapter 5 (sections 5.2-5.6, eqs. 5.1-5.13, Figs. 5.12-5.17, Table 5.2)"
description: >
  Q-learning (eq. 5.12) of the leg sequencing over the 729 x 729 state-action space restricted to the
  45927 feasible pairs, from s0 = 000000, with transitions simulated in PyBullet and memoised; six action-
  selection settings; then the greedy policy and the tripod gait walk on the dynamic model. The model of every
  feasible pair being simulated, value iteration gives the exact optimum Q* and pi* per reward; the learning is
  measured against pi* at checkpoints and pi* is walked like the learned gaits.
task: gait_learning
seed: 2013
replicates: 10             # the thesis shows one learning run per setting; epsilon-greedy (Algorithm 1, line 954) is the primary evidence: 10 learned walks per epsilon (30 in all) for the +x test; the other selections get the same count (one replicate count per experiment)
grid:
  selection: [random, egreedy_0.1, egreedy_0.2, egreedy_0.5, softmax, ucb]
params:
  iterations: 150000       # thesis: Figs. 5.15-5.16 run to 150000 iterations
  reward: fuzzy_lambda     # Algorithm 1 line 9 rewards with the Lambda FIS
  alpha: 0.5               # ASSUMPTION: thesis gives no learning rate; 0.5 weighs new and old evenly
  gamma: 0.8               # ASSUMPTION: thesis requires lambda < 1 only; 0.8 looks ~5 moves ahead
  softmax_beta: 5.0        # ASSUMPTION: eq. 5.8 beta; Q values lie within about +-1/(1-gamma) = +-5
  # ucb_reward_bound unset: eq. 5.9 R = 2, the width of the fuzzy reward range [-1, 1] (gait/learning_loop.ucb_R)
  rollout_steps: 60        # 60 actions = 15 tripod cycles (4 moves each) walked without resets
  control_walks: 4         # random feasible policies per unit: 4 x 60 units = 240 control walks (cost: each walk is 60 PyBullet moves)
  checkpoint_every: 5000   # learning measured against pi* (value iteration on the cached model) every 5000 iterations
quick:
  replicates: 1
  params: {iterations: 60, rollout_steps: 8, control_walks: 1}   # smoke sizes: each new (s, a) pair is a PyBullet move
