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
  - name: selection
    parameter: selection
    chosen: egreedy_0.2
    alternatives: [egreedy_0.1, random]
    why: >-
      The thesis does not say which action selection learned with the fault. Algorithm 1 uses epsilon-greedy
      (ours, 0.2); 0.1 is the thesis's other small epsilon, random its baseline selection. 0.5 is not offered: it
      is closer to random than to the Algorithm.
    source: "003 line 954 (Algorithm 1: epsilon-greedy), sections 5.5 / 5.7 (the fault, no selection named)"
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse gait_learning_fault --replicates 1: 11 universes x 2 units; each settle_margin value fills its own gait cache (the whole feasible set, the dominant cost); the others reuse the chosen one's.
