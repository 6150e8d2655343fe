name: table2_learning_rate
title: "Table 2 - obstacle avoidance learning with alpha in {0.25, 0.5, 0.75, 1} (Figs. 18-19)"
source: "001_35fba935060f4212.txt, section 4.5, Table 2, Figs. 18-19 (states and rewards: section 3.1; reward signs: 002_8da5b2c7d04f2746.txt)"
description: >
  One robot per replicate learns obstacle avoidance online (section 4.4: Q learning applied in the
  obstacle-avoidance behaviour only) as the top layer of the Fig. 7 subsumption robot: it acts only where an
  obstacle is near (states 1-3); in state 0 only wander drives (the learned behaviour alone, no fixed stop or
  search target). Simple arena, a sequence of trials, each from a start drawn in front of the obstacle
  (start_ahead_m below); the Q-table carries over from trial to trial. A trial is finished when the robot has passed the obstacle: its axle crosses a goal line 0.75 m ahead of
  home (0.19 m past the obstacle's far face); otherwise it ends unfinished at the timeout or when stuck. Table 2: time to
  finish in the first trial (before learning) and in the last trial (after learning).
task: q_avoid
seed: 2045
replicates: 10              # ten robots per learning rate (the paper: one each)
grid:
  alpha: [0.25, 0.5, 0.75, 1.0]   # section 4.5
params:
  learn: avoid
  arena: simple
  home: home_centre         # faces the obstacle head-on, 0.44 m before its near face
  start_ahead_m: [0.10, 0.22]   # each trial starts in front of the obstacle (issue 30, the paper's early bumps):
                            # the axle 0.10-0.22 m ahead of home (uniform), so the ultrasonic sensors are 0.17-0.29
                            # m from the near face: "near" (< 30 cm) at once, outside "very near" (15 cm), and a
                            # forward action (10 cm per iteration) reaches very near within its first 1-2 iterations
  start_lateral_m: 0.10     # ... uniform +/- 0.10 m sideways (the face is 0.40 m wide: both cones still on it)
  start_yaw_rad: 0.26       # ... heading uniform +/- 15 deg
  gamma: 0.7                # section 4.4
  policy: greedy            # section 4.4 ("greedy method")
  tie_break: first          # ties to the first action in the list's order (forward first): what the paper's NXC
                            # program implies (sec. 3.2; an argmax loop `if (Q[s][i] > best)` keeps the first
                            # maximum; a random tie-break needs extra code the text never mentions)
  q_init: 0.0               # "initialize Q arbitrarily": zeros, the NXC array default
  n_trials: 10              # paper silent; enough for the first-vs-last comparison
  goal: line
  goal_distance_m: 0.75     # goal line 0.75 m ahead of home = 0.19 m past the obstacle's far face
  timeout_s: 20             # paper's slowest obstacle run is 15 s (Table 2)
  control_period_s: 0.1     # NXC loop: the two ultrasonic sensors pinged in turn (~40 ms each) + learning
  iteration_s: 0.5          # one learning iteration holds its action until the state changes or 0.5 s (10 cm
                            # at the 0.2 m/s forward action): very near is 1-2 iterations from near
  scope: layer              # 001 sec. 3.1 Fig. 7 pseudo-code ("IF distance sensors is near the obstacle THEN
                            # robot learns to avoid the obstacle ELSE ..."): the learner is released in states
                            # 1-3 (an obstacle near); in state 0 the layer below it drives and its iterations
                            # teach the learner V(0)
  lower_layers: wander      # sec. 4.4 "Q learning is applied in obstacle avoidance behavior only": below the
                            # learner only wander ("Robot is wandering everywhere"); no fixed stop or search
                            # target, so the trial ends at the obstacle task's own finish, the goal line
  us_near_cm: 30            # state "near" and avoid releaser: 2.5 robot lengths of warning at 0.2 m/s
  us_very_near_cm: 15       # reward "very near": the front of the robot about 10 cm from the obstacle
quick:
  replicates: 2
  params: {n_trials: 5}

assumptions:
  - name: us_thresholds
    parameter: [us_near_cm, us_very_near_cm]
    chosen: [30.0, 15.0]
    alternatives: [[25.0, 10.0], [40.0, 20.0]]
    why: >-
      State "near" (the learner's release and states 1-3) and the reward's "very near" have no distances in the
      paper. 30 / 15 cm is ours (2.5 robot lengths of warning at 0.2 m/s); 25 / 10 cm is the Table 1 robot's; 40 / 20
      cm warns earlier still. Nearer than 25 cm leaves one or two learning iterations between near and a collision.
    source: "001 lines 169-177 (states and rewards by near / very near, no numbers)"
  - name: goal_line
    parameter: goal_distance_m
    chosen: 0.75
    alternatives: [0.65, 1.0]
    why: >-
      The paper counts a trial done when the obstacle is passed, with no finish line. Ours is 0.19 m past the
      obstacle's far face; 0.65 m is just past it (0.09 m), 1.0 m half a metre past. Before the far face (< 0.56 m)
      a robot would finish without passing.
    source: "001 lines 257-259 (obstacle-avoidance trials, no finish)"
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
  - name: trial_start
    parameter: [start_ahead_m, start_lateral_m, start_yaw_rad]
    chosen: [[0.10, 0.22], 0.10, 0.26]
    alternatives: [[null, 0.0, 0.0]]
    why: >-
      Where each learning trial starts is not given. Ours (issue 30): in front of the obstacle, 0.10-0.22 m ahead of
      home, +-0.10 m sideways, +-15 deg, so the early trials bump as the paper's do; the alternative is the home
      itself every trial (0.44 m before the obstacle, pose jitter only), the earlier reading.
    source: "001 lines 257-259 (trials of the simple obstacle structure; no start)"
