# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout 1 of a
# seeded family drawn from the text alone ("some obstacles and one candle ... three different home
# positions"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.
# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([30, 1]), 3 draws rejected).
# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle
# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: home1 yes, home2 yes, home3 yes.
name: complete_family_1
description: "Fig. 9 reconstruction drawn from the text (layout 1): 2.4 x 1.8 m, 3 obstacles, one candle, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes: []
cylinders:
  - {name: cyl_1, x_m: 2.334, y_m: 0.345, radius_m: 0.066, height_m: 0.25}
  - {name: cyl_2, x_m: 2.252, y_m: 0.086, radius_m: 0.086, height_m: 0.25}
  - {name: cyl_3, x_m: 1.359, y_m: 0.755, radius_m: 0.099, height_m: 0.25}
candle:
  x_m: 0.387
  y_m: 0.727
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle counts on axis at 1 m (fades as 1/d^2)
homes:                    # headings face the floor's centre (the text gives none)
  home1: {x_m: 1.72, y_m: 0.426, heading_rad: 2.402}
  home2: {x_m: 1.765, y_m: 1.032, heading_rad: -2.913}
  home3: {x_m: 1.154, y_m: 1.589, heading_rad: -1.504}
