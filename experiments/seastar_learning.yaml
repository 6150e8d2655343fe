name: seastar_learning
title: "Does hybrid coordination speed up fuzzy Q-learning? OA-FQL and TS-FQL under HHCN vs competitive, and one monolithic FQL"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion (the claim), Figs. 5-8 (the architecture)"
description: >
  The same two FQL behaviours (OA-FQL, TS-FQL) with the same stop and wander behaviours, learned from empty q-tables
  under the hybrid coordination hierarchy (Carreras nodes, k = 1) or under competitive coordination (the
  highest-priority active behaviour drives alone), and against one monolithic FQL over all five inputs (243 rules,
  both action sets, reward (8) + (9)). One robot per replicate runs many episodes from the same home to the static
  light, its q-tables kept. Criterion and test: see the report.
task: seastar_nav
seed: 9003
replicates: 10
grid:
  coordinator: [hybrid, competitive, monolithic]   # monolithic: one FQL over all five inputs (the optional third arm)
params:
  arena: cluttered
  home: home2               # 1.56 m from the light, in view past box_mid's top corner (from home3, box_mid hides the
                            # light and stands 0.35 m ahead: the robot spent most episodes against it, never seeing
                            # the light; the paper's Fig. 10 start is an image we do not have)
  light: static
  k: 1
  n_episodes: 10            # per robot; 30 robots x 10 x <= 120 s = 36 000 simulated s, at most ~25 min on 2 idle
                            # cores at the ~12x real time of one walking worker; 10 robots per arm and 10 episodes
                            # each, enough for the 3-in-a-row criterion and the Mann-Whitney test
  timeout_s: 120            # the straight line home2 -> light is 1.56 m, 24 s at the 0.064 m/s top speed: 120 s
                            # leaves 5x that for detours (at 80 s most successful episodes ended at 68-75 s: the
                            # timeout, not the policy, decided many of them)
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
quick:
  replicates: 1
  params: {n_episodes: 2, timeout_s: 40}   # timing and plumbing only: too short to reach the light
