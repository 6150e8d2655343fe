name: table1_coordination_simple
title: "Table 1 in the simple arena - the second reading of sec. 4.1 ('see Figure 10')"
source: "001_35fba935060f4212.txt, section 4.1 (line 224: 'three different home positions (see Figure 10.)'), Table 1"
description: >
  The text places the three homes in Fig. 9, the complete arena (sec. 3.2), but says the Table 1 runs started
  from three home positions "see Figure 10", the simple arena (one obstacle, one candle). This experiment is that
  second reading: the Table 1 robots (subsumption and motor schema, the same parameters as table1_coordination)
  from the three homes of the reconstructed simple arena. A separate file rather than an `arena` grid knob:
  the two arenas have different homes (a grid over arena x home would pair homes with arenas they are not in),
  and each reading gets its own verdicts. The text does not say which of the simple arena's homes is Table 1's
  position 1, 2 or 3, so only the per-home direction of the claims is tested, not the paper's times per home.
task: reach_target
seed: 2012
replicates: 10
grid:
  home: [home_left, home_centre, home_right]
  coordinator: [subsumption, motor_schema]
params:
  arena: simple
  timeout_s: 120          # as table1_coordination (2.5x the paper's slowest 47 s)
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
  # Not varied: the simple arena (arenas/simple.yaml, a reconstruction of Fig. 10) has no second layout.
