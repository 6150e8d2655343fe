name: table1_small
title: "Golden check: Table 1 in small (3 homes x 2 coordinators x 2 replicates, 30 s timeout)"
source: "001_35fba935060f4212.txt, section 4.1, Table 1"
task: reach_target
seed: 2011
replicates: 2
grid:
  home: [home1, home2, home3]
  coordinator: [subsumption, motor_schema]
params:
  arena: complete
  timeout_s: 30
