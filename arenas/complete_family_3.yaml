# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout 3 of a
# seeded family drawn from the text alone ("some obstacles and one candle ... three different home
# positions"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.
# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([30, 3]), 3 draws rejected).
# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle
# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: home1 yes, home2 yes, home3 no.
name: complete_family_3
description: "Fig. 9 reconstruction drawn from the text (layout 3): 2.4 x 1.8 m, 3 obstacles, one candle, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes:
  - {name: box_3, x_m: 0.817, y_m: 0.861, size_x_m: 0.378, size_y_m: 0.308, height_m: 0.25}
cylinders:
  - {name: cyl_1, x_m: 2.318, y_m: 0.34, radius_m: 0.082, height_m: 0.25}
  - {name: cyl_2, x_m: 1.248, y_m: 0.084, radius_m: 0.084, height_m: 0.25}
candle:
  x_m: 0.573
  y_m: 0.338
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle counts on axis at 1 m (fades as 1/d^2)
homes:                    # headings face the floor's centre (the text gives none)
  home1: {x_m: 1.941, y_m: 0.469, heading_rad: 2.615}
  home2: {x_m: 2.098, y_m: 0.96, heading_rad: -3.075}
  home3: {x_m: 0.754, y_m: 1.536, heading_rad: -0.959}
