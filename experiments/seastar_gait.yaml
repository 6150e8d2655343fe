name: seastar_gait
title: "Sea-star walking - forward, backward, shift and rotate by the legs, >= 3 feet on the ground"
source: "000_c9ea17c6a866ab49.txt, section 'Mechanical Design' (5 legs 72 deg apart, 3 DoF, hip -50..50 deg, at least 3 feet on the ground, N = (2k-1)!); Fig. 1"
description: >
  The five-legged sea-star (geometry reconstructed, every value the paper does not give marked as an assumption in
  robots/seastar/geometry.yaml) walks each body command with a five-leg ripple gait (two non-adjacent legs in the air
  at most) by 15 position-controlled HS-422 servos in PyBullet on flat ground; nothing is applied to the body.
  Measured: feet on the ground at every servo update, centre of mass inside the support polygon, speed and turn rate
  against the command, falls. Replicates differ by the start pose (position and heading jitter).
task: seastar_walk
seed: 2012
replicates: 5
grid:
  motion: [forward, backward, shift_left, shift_right, rotate_left, rotate_right, arc_left]
  magnitude: [0.5, 1.0]
params:
  n_cycles: 5
  settle_s: 0.5
  jitter_xy_m: 0.01
  jitter_yaw_rad: 0.2          # ASSUMPTION: start heading jitter, rad (the paper reports no start poses)
quick:
  replicates: 2
  grid:
    motion: [forward, backward, shift_left, rotate_left]
    magnitude: [1.0]
  params:
    n_cycles: 3

assumptions:
  - name: start_heading
    parameter: jitter_yaw_rad
    chosen: 0.2
    alternatives: [0.05, 0.5]
    why: >-
      The paper reports no start poses. Ours: +-0.2 rad uniform heading jitter; +-0.05 rad is careful placement,
      +-0.5 rad a casual one. On flat ground the heading should not matter, so this tests whether a verdict rests
      on a lucky start.
    source: "000 section 'Mechanical Design' (no walking trials described)"
  - name: start_phase
    parameter: jitter_phase
    chosen: 0.0
    alternatives: [0.5]
    why: >-
      Every walk starts at the gait cycle's beginning (ours); the alternative starts each walk at a uniform random
      phase in the first half of the cycle, so a verdict cannot rest on one lucky first step.
    source: "000 Fig. 1 (gait not described beyond >= 3 feet on the ground)"
  - name: settle
    parameter: settle_s
    chosen: 0.5
    alternatives: [1.5]
    why: >-
      How long the robot stands before walking is ours (0.5 s); 1.5 s lets the servos settle fully first.
    source: "000 (no walking protocol given)"
  # Not varied: the gait (robots/seastar/geometry.yaml gait: period, duty, swing height, stride) is a geometry-file
  # value, not a task parameter.
  # multiverse (issue 34, its own command, not in reproduce): legbots multiverse seastar_gait at its own n (5): 5 universes x 70 units, ~200 unit-s at the bench's 0.56 unit-s per unit.
