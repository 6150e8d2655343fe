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

assumptions:
  - name: us_thresholds
    parameter: [us_near_cm, us_very_near_cm]
    chosen: [25.0, 10.0]
    alternatives: [[20.0, 8.0], [30.0, 15.0]]
    why: >-
      Avoid is released when an obstacle is "near" and reverses when "very near"; the paper gives no distances.
      25 / 10 cm is ours; 30 / 15 cm is what the obstacle-learning experiments use (a reader would ask why the robots
      differ); 20 / 8 cm is a shorter warning with very near kept above the sensor's 6 cm dead zone. Farther was not
      offered: from about 30 cm the candle itself (an ultrasonic target) releases avoid before stop fires
      (qlearning_navigation's note).
    source: "001 lines 104-110 (near / very near, no numbers)"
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
  - name: arena
    parameter: arena
    chosen: complete
    alternatives: [complete_family_1, complete_family_2, complete_family_3, complete_family_4, complete_family_5]
    why: >-
      Fig. 9, the complete arena, is an image missing from the text. Ours is layout 0 of a seeded family drawn from
      the text's constraints alone (walls, some obstacles, one candle, three homes, passages the robot can pass:
      tasks/nxt_arena_family.py, issue 30); the alternatives are layouts 1-5 of the same generator, none fitted to
      Table 1. The simple arena (the "see Figure 10" reading) has other homes, so it is its own experiment
      (table1_coordination_simple), not a universe here.
    source: "001 lines 202-204 (some obstacles, one candle, three homes; Fig. 9 not in the text), line 224"
