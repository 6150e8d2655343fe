# Simple arena of Wicaksono et al. (2011), Fig. 10: one obstacle and one candle.
# The figure is not in the text: a RECONSTRUCTED 1.5 m x 1.5 m layout. The obstacle stands between the start
# row and the candle; home_left / home_right sit either side (sec. 4.6 uses left and right homes for Q-learning
# search target), home_centre faces the obstacle (sec. 4.4-4.5 obstacle-avoidance learning).
name: simple
description: "Reconstructed Fig. 10 arena: 1.5 x 1.5 m, one obstacle, candle at the far side"
size_x_m: 1.5
size_y_m: 1.5
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0        # NXT light sensor raw reading with no candle, 0-1024 scale
boxes:
  - {name: box_middle, x_m: 0.75, y_m: 0.75, size_x_m: 0.40, size_y_m: 0.12, height_m: 0.25}
cylinders: []
candle:
  x_m: 0.75
  y_m: 1.25
  radius_m: 0.025
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0
homes:
  home_left: {x_m: 0.30, y_m: 0.25, heading_rad: 1.5708}
  home_right: {x_m: 1.20, y_m: 0.25, heading_rad: 1.5708}
  home_centre: {x_m: 0.75, y_m: 0.25, heading_rad: 1.5708}
