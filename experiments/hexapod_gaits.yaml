name: hexapod_gaits
title: "Hexapod walking - tripod vs wave gait (Figs. 3.7-3.9), speed vs eq. (1.1), one disabled leg"
source: "003_0efb416e21d204ad.txt, section 1.3.2 eq. (1.1), section 3.3 (eqs. 3.21-3.23, Figs. 3.7-3.11), Table 5.1"
description: >
  The SiWaReL hexapod (geometry fitted to Table 5.1) walks open-loop joint arrays from the IK, as the thesis's
  prototype did, in PyBullet under GWS 03T servo limits: tripod and wave gaits over two step lengths and two
  cycle times, healthy and with leg 2 limp or locked; replicates differ by a small initial-pose jitter.
task: hexapod_walk
seed: 2013
replicates: 5
grid:
  gait: [tripod, wave]
  step_length_m: [0.04, 0.08]     # 0.08 = Table 5.1's front-to-back stroke; 0.04 half of it
  period_s: [2.0, 4.0]            # ASSUMPTION: thesis gives no cycle time; wave at 2 s exceeds the servo speed
  faults: [none, leg2_limp, leg2_locked]   # ASSUMPTION: thesis does not say which leg failed; leg 2 is a middle leg
params:
  n_cycles: 3
  swing_height_m: 0.03            # ASSUMPTION: h of eq. (3.23); half the 6 cm lift of Table 5.1's lifted state
  jitter_xy_m: 0.005
  jitter_yaw_rad: 0.035
  jitter_q_rad: 0.01
quick:
  replicates: 1
  grid:
    step_length_m: [0.08]
    faults: [none, leg2_limp]

assumptions:
  - name: swing_height
    parameter: swing_height_m
    chosen: 0.03
    alternatives: [0.02, 0.045]
    why: >-
      h of eq. (3.23) is not given. Ours is half the 6 cm lift of Table 5.1's lifted state; 2 cm barely clears the
      ground at the stroke's ends, 4.5 cm is three quarters of the lift. The full 6 cm was left out for the budget
      (a reader could defend it too).
    source: "003 eq. (3.23) (h not given), Table 5.1 (lifted state)"
  - name: start_jitter
    parameter: [jitter_xy_m, jitter_yaw_rad, jitter_q_rad]
    chosen: [0.005, 0.035, 0.01]
    alternatives: [[0.01, 0.07, 0.02]]
    why: >-
      Replicates differ by a small start jitter only (the prototype's walks are single runs). Ours is 5 mm / 2 deg /
      0.01 rad; double it as a placement a reader would also accept. None at all makes the replicates one run.
    source: "003 sections 3.3-3.4 (one walk per gait shown)"
  - name: settle
    parameter: settle_s
    chosen: 0.5
    alternatives: [1.5]
    why: >-
      How long the robot stands before walking is ours (0.5 s); 1.5 s lets the servos settle fully first.
    source: "003 section 3.4 (the prototype's walks start from standing; no time given)"
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse hexapod_gaits at its own n (5): 5 universes x 120 units, ~670 unit-s at the bench's 1.1 unit-s per unit.
