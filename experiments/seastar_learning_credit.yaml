name: seastar_learning_credit
title: "Sensitivity: the learning comparison without our credit rule (credit: full, Jouffe's FQL step unchanged)"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion (the claim), Figs. 5-8 (the architecture)"
description: >
  Exploratory sensitivity run of seastar_learning (issue 20) without our credit rule: a behaviour that contributes
  to the executed command learns at the full alpha, not alpha x its share. The same two FQL behaviours (OA-FQL, TS-FQL) with the same stop and wander behaviours, learned from empty q-tables
  under the hybrid coordination hierarchy (Carreras nodes, k = 1) or under competitive coordination (the
  highest-priority active behaviour drives alone). One robot per replicate runs many episodes from the same home to the static
  light, its q-tables kept. Criterion, test, alpha and n are pre-registered in
  experiments/preregistration/seastar_learning.md (issue 20).
task: seastar_nav
seed: 9021                  # its own root seed (not the confirmatory run's 9020, not the pilot's 77001)
replicates: 10              # exploratory (not in the pre-registered family): robots per arm the budget left
grid:
  coordinator: [hybrid, competitive]
params:
  arena: cluttered
  home: home2               # 1.56 m from the light, in view past box_mid's top corner (from home3, box_mid hides the
                            # light and stands 0.35 m ahead); the paper's Fig. 10 start is an image we do not have
  light: static
  k: 1
  n_episodes: 5             # as seastar_learning
  timeout_s: 50             # as seastar_learning
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
  stop_on: floor            # registration 1's design, kept for this exploratory record (issue 33 did not rerun it)
  stop_value: zero
  wander_when: always
  ir_on: 300                # registration 1's step activations
  ir_full: 600
  light_full: 200
  arrive_radius_m: 0.3      # stop: the body centre within this of the lamp (issue 20)
  credit: full              # every behaviour with a share > 0 learns at the full alpha (exploratory, issue 20)
quick:
  replicates: 1
  params: {n_episodes: 1, timeout_s: 40}   # timing and plumbing only: too short to reach the light
