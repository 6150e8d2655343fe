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
