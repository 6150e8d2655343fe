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

assumptions:
  - name: alpha
    parameter: alpha
    chosen: 0.5
    alternatives: [0.1, 0.9]
    why: >-
      The thesis gives no learning rate for eq. (5.12). 0.5 weighs new and old evenly (ours); 0.1 and 0.9 are the
      usual slow and fast ends. A transition's reward is nearly deterministic (a memoised simulation), so even 0.9
      does not just chase noise.
    source: "003 eq. (5.12), line 930 (no learning rate given)"
  - name: gamma
    parameter: gamma
    chosen: 0.8
    alternatives: [0.5, 0.95]
    why: >-
      The thesis only requires lambda < 1. 0.8 looks about five moves ahead (ours); 0.5 about two (one tripod cycle
      is two moves), 0.95 about twenty.
    source: "003 line 930 (lambda < 1)"
  - name: forward_saturation
    parameter: reward_scales
    chosen: {forward_m: 0.03}
    alternatives: [{forward_m: 0.02}, {forward_m: 0.05}]
    why: >-
      The fuzzy rewards' memberships are in figures we do not have (Figs. 5.4-5.7); our 'forward' term is full at a
      3 cm advance, about one stride of the stance legs, so moves of 3 to 6 cm tie (issue 34). Full at 2 cm ties
      more moves, at 5 cm fewer (the issue's 2 / 3 / 5 cm). The other saturations (drift_m, tilt_rad, lambda_full)
      stay at ours here.
    source: "003 lines 836-848, Figs. 5.4-5.7 (membership functions are images)"
  - name: settle_margin
    parameter: margin_s
    chosen: 0.15
    alternatives: [0.05, 0.3]
    why: >-
      How long a simulated move runs after its slowest joint arrives is ours (0.15 s); 0.05 s cuts the body's
      settling short, 0.3 s lets it settle fully. Each value is a new transition simulation (its own gait cache).
    source: "003 section 5.2 (Sim(s, a): no timing of a move)"
  - name: softmax_beta
    parameter: softmax_beta
    chosen: 5.0
    alternatives: [1.0, 20.0]
    why: >-
      Eq. (5.8)'s greediness beta is not given. Q values lie within about +-1/(1-gamma) = +-5, so beta = 5 separates
      a one-unit difference by e^5 (ours); beta = 1 is nearly uniform over close values, 20 nearly greedy.
    source: "003 eq. (5.8) (beta not given)"
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse hexapod_gait_learning --replicates 1: 11 universes x 6 units; each settle_margin value fills its own gait cache (the whole feasible set, the dominant cost); the others reuse the chosen one's.
