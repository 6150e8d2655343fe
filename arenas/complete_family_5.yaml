# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout 5 of a
# seeded family drawn from the text alone ("some obstacles and one candle ... three different home
# positions"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.
# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([30, 5]), 2 draws rejected).
# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle
# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: home1 no, home2 yes, home3 yes.
name: complete_family_5
description: "Fig. 9 reconstruction drawn from the text (layout 5): 2.4 x 1.8 m, 3 obstacles, one candle, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes:
  - {name: box_2, x_m: 2.279, y_m: 0.148, size_x_m: 0.241, size_y_m: 0.245, height_m: 0.25}
  - {name: box_3, x_m: 1.474, y_m: 0.929, size_x_m: 0.109, size_y_m: 0.186, height_m: 0.25}
cylinders:
  - {name: cyl_1, x_m: 2.312, y_m: 0.366, radius_m: 0.088, height_m: 0.25}
candle:
  x_m: 2.106
  y_m: 1.279
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle counts on axis at 1 m (fades as 1/d^2)
homes:                    # headings face the floor's centre (the text gives none)
  home1: {x_m: 0.454, y_m: 0.432, heading_rad: 0.561}
  home2: {x_m: 0.627, y_m: 1.251, heading_rad: -0.55}
  home3: {x_m: 1.677, y_m: 0.305, heading_rad: 2.246}
