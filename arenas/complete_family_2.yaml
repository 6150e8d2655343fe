# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout 2 of a
# seeded family drawn from the text alone ("some obstacles and one candle ... three different home
# positions"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.
# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([30, 2]), 1 draws rejected).
# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle
# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: home1 yes, home2 yes, home3 yes.
name: complete_family_2
description: "Fig. 9 reconstruction drawn from the text (layout 2): 2.4 x 1.8 m, 3 obstacles, one candle, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes: []
cylinders:
  - {name: cyl_1, x_m: 1.923, y_m: 1.695, radius_m: 0.105, height_m: 0.25}
  - {name: cyl_2, x_m: 0.06, y_m: 0.608, radius_m: 0.06, height_m: 0.25}
  - {name: cyl_3, x_m: 0.73, y_m: 0.714, radius_m: 0.062, height_m: 0.25}
candle:
  x_m: 0.968
  y_m: 0.486
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle counts on axis at 1 m (fades as 1/d^2)
homes:                    # headings face the floor's centre (the text gives none)
  home1: {x_m: 1.602, y_m: 1.299, heading_rad: -2.361}
  home2: {x_m: 2.136, y_m: 0.628, heading_rad: 2.859}
  home3: {x_m: 2.122, y_m: 1.259, heading_rad: -2.771}
