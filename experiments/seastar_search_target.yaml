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

assumptions:
  - name: stop_cue
    parameter: stop_on
    chosen: light
    alternatives: [floor]
    why: >-
      Stop has the highest priority but what fires it is not given. Ours (issue 33): the largest light reading at
      eq. (9)'s upper threshold (800), the band where (9) pays +1 - the light "very near", as NXT paper 001's stop.
      The alternative is registration 1's 0.3 m floor disc, which lay inside the +1 band (hovering paid more than
      arriving).
    source: "000 line 23 (stop has highest priority; no trigger); 001 (stop on the light 'very near')"
  - name: stop_value
    parameter: stop_value
    chosen: held
    alternatives: [zero]
    why: >-
      The episode ends at stop, but stop is a behaviour that holds the robot at the light: ours bootstraps a
      learner's last transition on the held stop's value r_stop / (1 - gamma); zero is V = 0 (registration 1), under
      which the monolithic learner ((8) + (9)) prefers wandering clear to arriving.
    source: "000 line 23 (stop is a behaviour); eqs. (8)-(9)"
  - name: ts_activation
    parameter: [light_on, light_full]
    chosen: [160.0, 1024.0]
    alternatives: [[160.0, 800.0], [160.0, 200.0]]
    why: >-
      TS's activation shape is not given. Ours (issue 33): graded like OA's, 0 until the lamp is seen (ambient 150 +
      5 sd), linear in the reading to full scale. The alternatives: full at eq. (9)'s upper threshold (800, where stop
      fires), or registration 1's step (full at 200, 1 whenever the lamp is in view).
    source: "000 line 118 and eq. (9) (light sensors 0-1024, thresholds; no activation shape)"
  - name: ts_action_set
    parameter: ts_actions
    chosen:
      - {name: move_forward, forward: 1.0, lateral: 0.0, turn: 0.0}
      - {name: turn_right, forward: 0.2, lateral: 0.0, turn: -1.0}
      - {name: little_turn_right, forward: 0.7, lateral: 0.0, turn: -0.4}
      - {name: little_turn_left, forward: 0.7, lateral: 0.0, turn: 0.4}
      - {name: turn_left, forward: 0.2, lateral: 0.0, turn: 1.0}
      - {name: rotate_right, forward: 0.0, lateral: 0.0, turn: -1.0}
      - {name: rotate_left, forward: 0.0, lateral: 0.0, turn: 1.0}
      - {name: shift_right, forward: 0.0, lateral: -1.0, turn: 0.0}
      - {name: shift_left, forward: 0.0, lateral: 1.0, turn: 0.0}
      - {name: backward, forward: -1.0, lateral: 0.0, turn: 0.0}
    alternatives:
      - - {name: turn_right, forward: 0.2, lateral: 0.0, turn: -1.0}
        - {name: little_turn_right, forward: 0.7, lateral: 0.0, turn: -0.4}
        - {name: rotate_left, forward: 0.0, lateral: 0.0, turn: 1.0}
        - {name: shift_right, forward: 0.0, lateral: -1.0, turn: 0.0}
        - {name: shift_left, forward: 0.0, lateral: 1.0, turn: 0.0}
        - {name: backward, forward: -1.0, lateral: 0.0, turn: 0.0}
    why: >-
      "Ten actions" are announced and seven printed, little turn-right twice. Ours makes the printed set
      mirror-symmetric and adds move_forward (ten). The alternative is the print read literally: its six distinct
      actions, "rotate" one way (left: the printed turns all go right, and a set that cannot turn left at all is no
      reading anyone defends). No move_forward there: TS then closes in only by turning arcs.
    source: "000 line 118 (ten actions, seven printed)"
  - name: oa_activation
    parameter: [ir_on, ir_full]
    chosen: [24.0, 1024.0]
    alternatives: [[300.0, 1024.0], [300.0, 600.0]]
    why: >-
      OA's activation "is proportional to the distance". Ours (issue 33): 0 up to the IR noise floor (3 sd, 24
      counts), then linear in the nearness reading to the "collided" full scale. The alternatives start at eq. (8)'s
      d_k (300: OA silent where (8) pays +1), full at 1024 or at 600 (registration 1: the feet touch).
    source: "000 line 116 (activation proportional to the distance); eq. (8) (d_k, collision at 1024)"
  - name: wander_activation
    parameter: wander_when
    chosen: idle
    alternatives: [always]
    why: >-
      Wander has the lowest priority; its activation is not given. Ours: fully active only where no other behaviour
      responds (it fills in). Always fully active (registration 1), it takes (1 - a_TS) of every hybrid command and
      dilutes a partly active TS (pilot 77033: ~80 % wander far from the lamp).
    source: "000 line 23 (wandering has the lowest priority); Fig. 8 (OA-FQL and TS-FQL in one node)"
  - name: node_exponent
    parameter: k
    chosen: 1
    alternatives: [2]
    why: >-
      The hybrid node's formula is an image (Fig. 7); Carreras et al. (2005) give an integer k >= 1. k = 1 is the
      plain product; k = 2 lets the non-dominant behaviour through less. Larger k approaches the competitive
      coordinator, which the learning experiment compares against anyway.
    source: "000 Fig. 7 (image); Carreras et al. 2005 (k >= 1)"
  - name: oa_action_set
    parameter: oa_actions
    chosen:
      - {name: turn_right, forward: -0.3, lateral: 0.0, turn: -1.0}
      - {name: little_turn_right, forward: 0.4, lateral: 0.0, turn: -0.6}
      - {name: move_forward, forward: 1.0, lateral: 0.0, turn: 0.0}
      - {name: little_turn_left, forward: 0.4, lateral: 0.0, turn: 0.6}
      - {name: turn_left, forward: -0.3, lateral: 0.0, turn: 1.0}
    alternatives:
      - - {name: turn_right, forward: -0.3, lateral: 0.0, turn: -1.0}
        - {name: little_turn_right, forward: 0.4, lateral: 0.0, turn: -0.6}
        - {name: move_forward, forward: 1.0, lateral: 0.0, turn: 0.0}
        - {name: little_turn_left, forward: 0.4, lateral: 0.0, turn: 0.6}
    why: >-
      "Five actions" are announced and four printed; ours adds turn_left (the mirror of turn_right: the IR sensors are
      symmetric). The alternative is the printed four as they stand. Another fifth (backward, a stop) is not offered:
      nothing in the printed set backs straight off, and the escape rule already does.
    source: "000 line 109 (five actions, four printed)"
  - name: credit
    parameter: credit
    chosen: share
    alternatives: [full]
    why: >-
      How a behaviour that only contributes part of the executed command learns is not given. Ours: at alpha x its
      share; full is Jouffe's FQL step unchanged (every contributing behaviour at the full alpha).
    source: "000 Figs. 5-8 (hybrid coordination of FQL behaviours; no credit rule); Jouffe 1998"
  - name: start_home
    parameter: home
    chosen: home2
    alternatives: [home1]
    why: >-
      Fig. 10's start is an image we do not have. Ours, home2, sees the light past box_mid; home1 (bottom left,
      ~1.9 m away) is the other start with open ground towards the light. home3 is not offered: box_mid hides the
      light from it and stands 0.35 m ahead.
    source: "000 Fig. 10 (image)"
  # Not varied (no task parameter exists; listed for issue 34, the sea-star task is being changed elsewhere):
  # - the light cells' gain exponent (cos^4) and placement (both at the front, on the fore-aft axis): they are
  #   robots/seastar/geometry.yaml values (sensors.light_cos_power, light_angles_deg, light_axes_deg), not task
  #   parameters; varying them needs SeastarNavParams fields read by the robot's sensor set-up.
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse seastar_search_target --replicates 2: 12 universes x 4 units, ~1200 unit-s at the bench's 25 unit-s per unit.
