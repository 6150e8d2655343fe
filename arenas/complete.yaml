# Complete arena of Wicaksono et al. (2011), Fig. 9: several obstacles, one candle, three home positions.
# The figure is not in the text: this is a RECONSTRUCTED, plausible NXT-scale layout (2.4 m x 1.8 m, walls
# 0.3 m high, obstacles 0.25 m high so the ultrasonic sensors at 0.10 m see them and they hide the flame).
# Table 1's times (25/20, 47/45, 23/14 s) suggest home2 is the farthest/hardest start and home3 the easiest:
# home2 starts in the far corner (about 2.2 m from the candle, no line of sight), home1 about 1.8 m away
# with a cylinder on the straight line, home3 about 1.2 m away behind one low wall segment.
name: complete
description: "Reconstructed Fig. 9 arena: 2.4 x 1.8 m, five obstacles, candle top right, three homes"
size_x_m: 2.4
size_y_m: 1.8
wall_height_m: 0.3          # typical hardboard arena wall, m
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading in a dim room (no candle), 0-1024 scale
boxes:
  - {name: box_centre, x_m: 1.20, y_m: 0.90, size_x_m: 0.30, size_y_m: 0.30, height_m: 0.25}
  - {name: box_low_wall, x_m: 1.75, y_m: 0.35, size_x_m: 0.15, size_y_m: 0.45, height_m: 0.25}
  - {name: box_home3, x_m: 2.05, y_m: 0.85, size_x_m: 0.25, size_y_m: 0.10, height_m: 0.25}
cylinders:
  - {name: cyl_top, x_m: 1.00, y_m: 1.40, radius_m: 0.10, height_m: 0.25}
  - {name: cyl_left, x_m: 0.70, y_m: 0.75, radius_m: 0.08, height_m: 0.25}
candle:
  x_m: 2.10
  y_m: 1.45
  radius_m: 0.025           # a household candle, m
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0         # candle adds 60 raw counts on axis at 1 m (fades as 1/d^2), plausible for the NXT LED-off mode
homes:
  home1: {x_m: 0.30, y_m: 1.45, heading_rad: 0.0}      # top left, facing +x along the candle's row
  home2: {x_m: 0.30, y_m: 0.30, heading_rad: 0.0}      # bottom left corner, farthest from the candle
  home3: {x_m: 2.10, y_m: 0.25, heading_rad: 1.5708}   # bottom right, facing +y towards the candle
