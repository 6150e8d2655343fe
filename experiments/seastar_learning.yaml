name: seastar_learning
title: "Does hybrid coordination speed up fuzzy Q-learning? OA-FQL and TS-FQL under HHCN vs competitive, and one monolithic FQL"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion (the claim), Figs. 5-8 (the architecture)"
description: >
  The same two FQL behaviours (OA-FQL, TS-FQL) with the same stop and wander behaviours, learned from empty q-tables
  under the hybrid coordination hierarchy (Carreras nodes, k = 1) or under competitive coordination (the
  highest-priority active behaviour drives alone), and against one monolithic FQL over all five inputs (243 rules,
  both action sets, reward (8) + (9)). One robot per replicate runs many episodes from the same home to the static
  light, its q-tables kept. Criterion, test, alpha and n are pre-registered in
  experiments/preregistration/seastar_learning.md (issue 20).
task: seastar_nav
seed: 9020                  # the confirmatory run's root seed (issue 20); the pilot used 77001 (other unit seeds)
replicates: 20              # robots per arm: pre-registered in experiments/preregistration/seastar_learning.md (the
                            # largest n the 2-core budget allows; its power is stated there)
grid:
  coordinator: [hybrid, competitive]   # Amendment 1 (pre-registration): the monolithic arm (the third arm, units 40-59 of the
                            # 3-arm grid) dropped for compute; add `monolithic` back to run it
params:
  arena: cluttered
  home: home2               # 1.56 m from the light, in view past box_mid's top corner (from home3, box_mid hides the
                            # light and stands 0.35 m ahead); the paper's Fig. 10 start is an image we do not have
  light: static
  k: 1
  n_episodes: 5             # per robot (pre-registered; chosen from the pilot's cost, see the pre-registration)
  timeout_s: 50             # the straight line home2 -> the 0.3 m arrival disc is 1.26 m, 20 s at the 0.064 m/s top
                            # speed: 50 s leaves 2.5x that; the pilot's arrivals took 27-59 s (at 60 s)
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
  arrive_radius_m: 0.3      # stop: the body centre within this of the lamp (issue 20)
  credit: share             # ours (an assumption); experiments/seastar_learning_credit.yaml runs credit: full
quick:
  replicates: 1
  params: {n_episodes: 1, timeout_s: 40}   # timing and plumbing only: too short to reach the light
