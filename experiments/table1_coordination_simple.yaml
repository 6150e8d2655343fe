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
