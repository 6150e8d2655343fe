name: seastar_small
title: "Golden: sea-star FQL learning, hybrid vs competitive, 1 robot each x 3 short episodes"
source: "000_c9ea17c6a866ab49.txt, Conclusion (a miniature of experiments/seastar_learning.yaml)"
task: seastar_nav
seed: 4242
replicates: 3
grid:
  coordinator: [hybrid, competitive]
params:
  arena: cluttered
  home: home1
  light: static
  n_episodes: 3
  timeout_s: 6              # short episodes keep the whole run under 20 s
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
