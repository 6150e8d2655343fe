# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout 0 of a
# seeded family drawn from the text alone ("some obstacles and one candle ... three different home
# positions"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.
# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([30, 0]), 4 draws rejected).
# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle
# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: home1 no, home2 no, home3 yes.
name: complete
description: "Fig. 9 reconstruction drawn from the text (layout 0): 2.4 x 1.8 m, 4 obstacles, one candle, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes:
  - {name: box_4, x_m: 0.993, y_m: 0.771, size_x_m: 0.376, size_y_m: 0.369, height_m: 0.25}
cylinders:
  - {name: cyl_1, x_m: 1.149, y_m: 1.107, radius_m: 0.114, height_m: 0.25}
  - {name: cyl_2, x_m: 1.077, y_m: 0.953, radius_m: 0.119, height_m: 0.25}
  - {name: cyl_3, x_m: 0.842, y_m: 0.863, radius_m: 0.067, height_m: 0.25}
candle:
  x_m: 0.223
  y_m: 1.397
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle counts on axis at 1 m (fades as 1/d^2)
homes:                    # headings face the floor's centre (the text gives none)
  home1: {x_m: 1.224, y_m: 0.266, heading_rad: 1.609}
  home2: {x_m: 2.084, y_m: 0.281, heading_rad: 2.531}
  home3: {x_m: 0.632, y_m: 0.422, heading_rad: 0.7}
