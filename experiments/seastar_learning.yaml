name: seastar_learning
title: "Does hybrid coordination speed up fuzzy Q-learning? OA-FQL and TS-FQL under HHCN vs competitive and one monolithic FQL, between an untrained floor and a hand-written ceiling"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion (the claim), Figs. 5-8 (the architecture)"
description: >
  Registration 2 (issue 33; experiments/preregistration/seastar_learning_2.md). The same two FQL behaviours
  (OA-FQL, TS-FQL) with the same stop and wander behaviours, learned from empty q-tables under the hybrid
  coordination hierarchy (Carreras nodes, k = 1) or under competitive coordination (the highest-priority active
  behaviour drives alone), and one monolithic FQL over all five inputs (243 rules, both action sets, reward (8) +
  (9)). Stop fires on the light "very near" (eq. (9)'s +1 band) and a learner's last transition bootstraps on the
  value of the held stop. The ladder in the same run, same arena, start, timeout and seeds: each arm untrained
  (learn: false, q = 0: the floor) and the hand-written controller (coordinator: hand, behaviors/seastar_hand.py:
  the ceiling; `learn` does nothing for it, its two cells are two samples of the same controller). One robot per
  replicate runs many episodes from the same home to the static light, its q-tables kept.
task: seastar_nav
seed: 9033                  # the confirmatory run's root seed (registration 2); the pilot used 77033
replicates: 20              # robots per cell: registration 2 (sized from the pilot, see there)
grid:
  coordinator: [hybrid, competitive, monolithic, hand]
  learn: [true, false]      # false: the ladder's floor (the same behaviours, q = 0, no update)
params:
  arena: cluttered
  home: home2               # 1.56 m from the light, in view past box_mid's top corner
  light: static
  k: 1
  n_episodes: 15            # per robot (registration 2, from the pilot)
  timeout_s: 40             # registration 2: 2.2-3x the hand controller's 13-18 s, and below the untrained
                            # robots' arrivals (21-58 s at 60 s in the probe), so the floor sits clearly below the ceiling
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
  stop_on: light            # stop: the largest light reading at or above eq. (9)'s 800 (issue 33)
  stop_value: held          # the learners' bootstrap at stop: the held stop's value under (8)-(9) (issue 33)
  credit: share             # ours (an assumption); experiments/seastar_learning_credit.yaml runs credit: full
quick:
  replicates: 1
  grid: {coordinator: [hybrid, hand], learn: [true]}
  params: {n_episodes: 1, timeout_s: 20}   # timing and plumbing only
