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

assumptions:
  - name: light_near
    parameter: light_near
    chosen: 230.0
    alternatives: [215.0, 260.0]
    why: >-
      State "near" of the candle (the learner's release) has no level in the paper. 230 counts (30 over the 200
      ambient, ~1.4 m from the flame on axis) is ours; 215 (~2 m) releases the learner from farther, 260 (~1 m) only
      close by. Below ~210 sensor noise (sd 2 counts) alone releases it.
    source: "001 lines 184-186 (target near from left / right / both, no level)"
  - name: light_very_near
    parameter: light_very_near
    chosen: 330.0
    alternatives: [300.0, 400.0]
    why: >-
      The reward's "very near" has no level. 330 counts (~0.7 m on axis) is ours; 300 (~0.8 m) and 400 (~0.55 m)
      bracket it while staying between near and stop (700, the success reading).
    source: "001 lines 190-192 (reward very near, no level)"
  - name: wander_turn
    parameter: wander_turn_max
    chosen: 0.2
    alternatives: [0.1, 0.4]
    why: >-
      Wander has no numbers in the paper ("Robot is wandering everywhere"). 0.2 of full turn is ours; half and double
      bracket a near-straight drift and a meander; above 0.4 wander would turn as hard as avoid (avoid_turn 0.4) and
      no longer be the weakest behaviour.
    source: "001 lines 113, 160 (wandering, no turn range)"
  - name: wander_period
    parameter: wander_period_s
    chosen: 1.0
    alternatives: [0.5, 2.0]
    why: >-
      How often wander draws a new turn is not given. 1 s is ours; half and double of it. Much shorter is sensor-rate
      jitter (the control period is 0.05-0.1 s), much longer crosses the arena on one draw.
    source: "001 lines 113, 160 (wandering, no period)"
  - name: start_pose
    parameter: [pose_jitter_xy_m, pose_jitter_yaw_rad]
    chosen: [0.01, 0.035]
    alternatives: [[0.03, 0.1]]
    why: >-
      The robot is put at a home by hand; the paper gives no placement error. 1 cm / 2 deg is careful placement,
      3 cm / 6 deg a casual one. No jitter at all is not offered: replicates would then differ by sensor noise alone.
    source: "001 lines 202-204 (three home positions, no poses)"
  - name: q_init
    parameter: q_init
    chosen: 0.0
    alternatives: [-2.0, 2.0]
    why: >-
      "Initialize Q(s, a) arbitrarily". Zeros are the NXC array default (ours); -2 and +2 are pessimistic and
      optimistic starts of the size of the section 3.1 rewards (+-2 for obstacle avoidance; search target pays up to
      +4). Larger magnitudes take the robot many trials just to unlearn, which no figure shows.
    source: "001 line 60 (Initialize Q arbitrarily); rewards 001 lines 173-177 and 188-192, signs 002 section 3.1"
  - name: tie_break
    parameter: tie_break
    chosen: first
    alternatives: [random]
    why: >-
      Greedy selection's ties (every first visit of a state, Q all zero) are not discussed. First, the list's first
      action (forward), is what an NXC argmax loop with a strict > does (issue 30's choice); random is the textbook
      tie-break, which the program would need extra code for. Nothing else is a tie-break a reader would propose.
    source: "001 line 257 (greedy method), sec. 3.2 (NXC program, not shown)"
  # Not varied:
  # - ultrasonic thresholds: no fixed avoid drives here (lower_layers: wander); they only label the logged state_avoid.
