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

assumptions:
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
  - name: wander_turn
    parameter: wander_turn_max
    chosen: 0.5
    alternatives: [0.25, 1.0]
    why: >-
      Wandering has the lowest priority and no numbers. Half of full turn is ours; a quarter and full turn bracket
      a drift and a spin.
    source: "000 line 23 (wandering, lowest priority; no numbers)"
  - name: wander_period
    parameter: wander_period_s
    chosen: 4.0
    alternatives: [2.0, 8.0]
    why: >-
      How often wander redraws is not given. 4 s (about three gait cycles of 1.2 s) is ours; half and double.
      Below one gait cycle the command changes mid-step.
    source: "000 line 23 (no period)"
  # Not varied (no task parameter exists; listed for issue 34, the sea-star task is being changed elsewhere):
  # - the light cells' gain exponent (cos^4) and placement (both at the front, on the fore-aft axis): they are
  #   robots/seastar/geometry.yaml values (sensors.light_cos_power, light_angles_deg, light_axes_deg), not task
  #   parameters; varying them needs SeastarNavParams fields read by the robot's sensor set-up.
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse seastar_wander --replicates 2: 9 universes x 2 units, ~420 unit-s at the bench's 24 unit-s per unit.
