name: table1_coordination
title: "Table 1 - time to reach the candle, subsumption vs motor schema"
source: "001_35fba935060f4212.txt, section 4.1, Table 1 (trajectories: section 4.2, Figs. 11-12)"
description: >
  The NXT robot drives from each of the three homes of the (reconstructed) complete arena to the candle,
  once under subsumption and once under motor-schema coordination; an episode succeeds when the stop
  behaviour fires (either light sensor reads the candle "very near").
task: reach_target
seed: 2011
replicates: 10
grid:
  home: [home1, home2, home3]
  coordinator: [subsumption, motor_schema]
params:
  arena: complete
  timeout_s: 120          # 2.5x the paper's slowest time (47 s); failures are reported, not hidden
quick:
  replicates: 2
  params: {timeout_s: 60}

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
  - name: schema_wander
    parameter: wander
    chosen: subsumption
    alternatives: [noise]
    why: >-
      Motor schema sums a "wandering behavior contribution" of the same four behaviours subsumption has; ours is
      subsumption's own wander as a vector (issue 30). A reader who knows Arkin's (1989) motor schemas could read it
      as his noise schema (a random world-frame direction held for a while): behaviors/noise.py, the alternative.
      Issue 34 measured motor schema's wander alone changing Table 1 from 10/10 to 5/10 (homes 1-2).
    source: "001 lines 88, 119, 129 (same behaviours, mixed; wandering contribution); Arkin 1989 (noise schema)"
  - name: schema_wander_gain
    parameter: gain_wander
    chosen: 0.3
    alternatives: [0.15, 0.6]
    why: >-
      Motor schema sums a "wandering behavior contribution" with no weight given. 0.3 (against avoid 1.0, seek 0.7)
      is ours; half and double of it. From seek's 0.7 up, wander would weigh as much as the target, no longer the
      least important behaviour (line 100).
    source: "001 line 129 (wandering contribution summed, no gain), line 100 (wandering the least important)"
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
