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

assumptions:
  - name: stop_radius
    parameter: arrive_radius_m
    chosen: 0.3
    alternatives: [0.2, 0.45]
    why: >-
      Stop has the highest priority but what fires it is not given. Ours: the body centre within 0.3 m of the lamp
      (the feet, reaching ~0.17 m from the centre, then ~0.1 m from its 0.03 m base). At 0.2 m the feet touch the
      base; 0.45 m stops two plate diameters out. The 0.6-0.8 m stop of an earlier version was judged not "reaching"
      the light (issue 20).
    source: "000 line 23 (stop has highest priority; no trigger)"
  - name: ts_activation
    parameter: [light_on, light_full]
    chosen: [160.0, 200.0]
    alternatives: [[155.0, 180.0], [160.0, 300.0]]
    why: >-
      TS's activation shape is not given. Ours: 0 below the 150 ambient + 5 sd (160), full at ambient + 25 sd (200).
      The alternatives saturate sooner (180) or only at eq. (9)'s lower threshold (300), below which eq. (9)
      punishes.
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
    chosen: [300.0, 600.0]
    alternatives: [[200.0, 600.0], [300.0, 900.0]]
    why: >-
      OA's activation "is proportional to the distance": a ramp, its ends not given. Ours starts at eq. (8)'s d_k
      (300 counts, ~0.17 m) and is full at 600 (~0.06 m, the feet touch); the alternatives start earlier (200) or
      saturate only near a collision (900; eq. (8) counts a collision above 1000). A ramp starting beyond d_k was not
      offered: eq. (8) withholds its reward there already (0 above d_k), so OA would act only after its reward fell.
    source: "000 line 116 (activation proportional to the distance); eq. (8) (d_k, collision at 1024)"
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
    chosen: full
    alternatives: [share]
    why: >-
      This experiment runs Jouffe's FQL step unchanged (full alpha for every contributing behaviour); share (alpha x
      the behaviour's share of the command) is seastar_learning's rule.
    source: "000 Figs. 5-8 (no credit rule); Jouffe 1998"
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
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse seastar_learning_credit --replicates 3: 12 universes x 6 units, ~1150 unit-s at the bench's 16 unit-s per unit.
