name: seastar_search_target
title: "Sea-star reaching a static and a moving light while avoiding obstacles (Fig. 10)"
source: "000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Results b, Fig. 10; the moving light: section FQL and HHCN"
description: >
  The full hierarchy stop > OA-FQL > TS-FQL > wander of hybrid coordination nodes, both FQL behaviours learning
  online and keeping their q-tables across a robot's episodes. The light is static (the candle of the arena) or
  moving along the arena's scripted light_path ("a moving light source, displaced manually"). Success = the stop
  behaviour fires: the light very near, the largest light reading at or above eq. (9)'s 800 (issue 33; see
  behaviors.seastar.light_very_near), the learners bootstrapping on the held stop's value.
task: seastar_nav
seed: 9002
replicates: 5
grid:
  light: [static, moving]
params:
  arena: cluttered
  home: home2               # 1.56 m from the light, in view past box_mid's top corner (from home3, box_mid hides the
                            # light and stands 0.35 m ahead: the robot spent most episodes against it, never seeing
                            # the light; the paper's Fig. 10 start is an image we do not have)
  coordinator: hybrid
  k: 1
  n_episodes: 5
  timeout_s: 90             # issue 20 (90 s inside the shared 2-core budget); the moving light leaves slower
                            # arrivals than seastar_learning's static-light 40 s (issue 33)
  stop_on: light            # stop: the light very near, eq. (9)'s +1 band (issue 33; was a 0.3 m floor disc)
  stop_value: held          # the learners' bootstrap at stop: the held stop's value under (8)-(9) (issue 33)
  wander_when: idle         # wander fills in only where neither FQL behaviour responds (issue 33)
  iteration_s: 1.2          # one FQL iteration = one gait cycle (robots/seastar/geometry.yaml gait.period_s), s
quick:
  replicates: 1
  params: {n_episodes: 1, timeout_s: 30}
