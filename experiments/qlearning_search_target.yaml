name: qlearning_search_target
title: "Q-learning search target from two homes either side of the candle (Figs. 20-21)"
source: "001_35fba935060f4212.txt, section 4.6, Figs. 20-21 (states and rewards: section 3.1; reward signs: 002_8da5b2c7d04f2746.txt, section 3.1)"
description: >
  Search target is the learned behaviour (section 4.6) in the Fig. 7 subsumption robot; it acts only where the
  candle is near (states 1-3) and only wander drives in state 0 (the learned behaviour alone: no fixed avoid or
  stop). One robot per replicate and home runs a sequence of trials in the simple arena; its Q-table carries
  over. A trial is finished when a light sensor reads the stop level (the candle reached); otherwise it ends
  unfinished at the timeout or when stuck. Fig. 21's measure is the number of search-target learning iterations
  to get there.
task: q_search
seed: 2046
replicates: 10
grid:
  home: [home_left, home_right]   # section 4.6: "left and right side of target"
params:
  learn: search
  arena: simple
  alpha: 0.7                # section 4.6 "fixed learning rate": the section 4.4 value
  gamma: 0.7
  policy: greedy
  tie_break: first          # greedy ties to the first action in the list's order: the paper's NXC program implies
                            # it (an argmax loop with a strict `>` keeps the first maximum; see qlearning_fixed_alpha)
  q_init: 0.0
  n_trials: 10              # paper silent
  goal: candle
  timeout_s: 30             # twice the slowest obstacle-avoidance time of Table 2
  control_period_s: 0.1     # NXC loop period (two ultrasonic pings in turn)
  iteration_s: 0.5          # one learning iteration holds its action until the state changes or 0.5 s
  scope: layer              # 001 sec. 3.1 Fig. 7 pseudo-code ("IF light sensors is near with candle light THEN
                            # robot learns to move toward candle light ELSE Robot is wandering everywhere"):
                            # the learner is released in states 1-3 (the candle near); in state 0 wander drives
                            # and its iterations teach the learner V(0)
  lower_layers: wander      # sec. 4.6 "Q learning is applied in search target behavior only": the learner and
                            # wander alone; the stop reading at the candle only ends the trial
  us_near_cm: 25            # as the Table 1 robot (no fixed avoid drives here; logged state_avoid only)
  us_very_near_cm: 10       # as the Table 1 robot
  light_near: 230           # state "near": 30 counts over the 200 ambient, ~1.4 m from the flame on axis
  light_very_near: 330      # reward "very near": ~0.7 m on axis; both sensors above it only when facing the candle
  light_stop: 700           # stop = success, about 0.35 m from the flame (as in Table 1)
quick:
  replicates: 3
  params: {n_trials: 5}
