name: target_vs_obstacle
title: "Fig. 13 - target versus obstacle: candle and obstacle both near the robot"
source: "001_35fba935060f4212.txt, section 4.3, Fig. 13"
description: >
  The candle and a small box are both near the robot at the start (reconstructed scene): seeking the
  light steers towards the box. The paper reports that subsumption avoids the obstacle and leaves the
  target while motor schema keeps the target.
task: reach_target
seed: 2013
replicates: 10
grid:
  coordinator: [subsumption, motor_schema]
params:
  arena: target_vs_obstacle
  home: home1
  timeout_s: 30           # the candle is 0.75 m away; a robot that keeps the target needs a few seconds
quick:
  replicates: 3
