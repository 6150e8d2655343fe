name: qlearning_navigation
title: "Q-learning obstacle avoidance inside subsumption on the complete arena, against the fixed robot (Fig. 22)"
source: "001_35fba935060f4212.txt, section 4.7, Fig. 22 (baseline: section 4.1, Table 1 subsumption robot)"
description: >
  The full autonomous-navigation task of Table 1 (complete arena, reach the candle) with the obstacle-avoidance
  layer learned online (learn: avoid) or fixed (learn: none, the non-learning subsumption robot of Table 1 with
  the same releasers); search target, stop and wander are the fixed behaviours in both. One robot per replicate
  runs a sequence of trials from the same home; a trial succeeds when the stop behaviour fires at the candle.
task: q_navigation
seed: 2047
replicates: 5
grid:
  learn: [none, avoid]
  home: [home1, home2, home3]
params:
  arena: complete
  alpha: 0.7                # the section 4.4 learner
  gamma: 0.7
  policy: greedy
  tie_break: first          # greedy ties to the first action in the list's order: the paper's NXC program implies
                            # it (an argmax loop with a strict `>` keeps the first maximum; see qlearning_fixed_alpha)
  q_init: 0.0
  n_trials: 5               # paper silent: "after some learning time"
  goal: candle
  timeout_s: 120            # as Table 1's experiment (2.5x the paper's slowest 47 s)
  control_period_s: 0.1     # NXC loop period (two ultrasonic pings in turn)
  iteration_s: 0.5          # one learning iteration holds its action until the state changes or 0.5 s
  scope: layer              # Fig. 7: the learner is the top subsumption layer, released in states 1-3; in state 0
                            # the lower layers drive and their iterations teach it the value of state 0
  lower_layers: hierarchy   # sec. 4.7: the full Fig. 7 subsumption below the learner (stop, search target,
                            # wander), the same fixed layers as the learn: none robot
  us_near_cm: 25            # the Table 1 robot's avoid releaser, also the learner's state "near"; at 30 cm
                            # the candle (an ultrasonic target) releases avoid before stop fires
  us_very_near_cm: 10       # Table 1 robot: reward "very near"; the fixed avoid reverses below it
quick:
  replicates: 1
  grid: {home: [home1]}
  params: {n_trials: 3, timeout_s: 90}
