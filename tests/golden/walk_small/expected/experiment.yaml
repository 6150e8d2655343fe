name: walk_small
title: "Golden: hexapod tripod and wave gaits walked on the legs, 4 replicates each, 2 cycles"
source: "003_0efb416e21d204ad.txt, section 3.3 (a miniature of experiments/hexapod_gaits.yaml)"
task: hexapod_walk
seed: 2013
replicates: 4
grid:
  gait: [tripod, wave]
params:
  step_length_m: 0.08
  period_s: 2.0
  n_cycles: 2
  swing_height_m: 0.03
