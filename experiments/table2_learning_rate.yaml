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
