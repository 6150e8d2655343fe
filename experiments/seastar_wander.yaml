name: seastar_wander
title: "Sea-star wandering with FQL obstacle avoidance in the cluttered arena (Fig. 9)"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Results a, Fig. 9 (simulation wandering)"
description: >
  The five-legged robot walks on its legs with two behaviours under the hybrid coordination node: OA-FQL (three IR
  inputs, eq. 8 reward, learning online from an empty q-table) over wandering; no target. Measured per episode:
  coverage of the arena (share of 0.1 m cells the body centre visited) and collisions (new contacts with walls or
  obstacles). The q-table is kept across a robot's episodes.
task: seastar_nav
seed: 9001
replicates: 5
params:
  arena: cluttered
  home: home1
  light: none               # Fig. 9: wandering only (stop and target search left out)
  coordinator: hybrid
  k: 1
  n_episodes: 3
  timeout_s: 120            # each episode walks this long, s
  wander_when: idle         # issue 33: wander drives where OA does not respond; OA's activation is graded with the
                            # IR reading from its noise floor (the sea-star task's defaults)
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
quick:
  replicates: 1
  params: {n_episodes: 1, timeout_s: 30}
