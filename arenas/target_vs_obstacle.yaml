# Target-versus-obstacle arena of Wicaksono et al. (2011), sec. 4.3 / Fig. 13: candle and obstacle both near the robot.
# The figure is not in the text: a RECONSTRUCTED layout. The robot starts facing +y; a small box stands about
# 0.25-0.3 m ahead on its front-right (in the right ultrasonic cone) and the candle about 0.75 m away further
# to the right, just clear of the box's line of sight: turning away from the box means turning away from the light.
name: target_vs_obstacle
description: "Reconstructed Fig. 13 scene: obstacle front-right near the robot, candle beyond it to the right"
size_x_m: 1.5
size_y_m: 1.5
wall_height_m: 0.3
wall_thickness_m: 0.02
ambient_light: 200.0
boxes:
  - {name: box_near, x_m: 0.62, y_m: 0.62, size_x_m: 0.16, size_y_m: 0.08, height_m: 0.25}
cylinders: []
candle:
  x_m: 1.00
  y_m: 0.85
  radius_m: 0.025
  height_m: 0.12
  flame_above_m: 0.02
  light_at_1m: 60.0
homes:
  home1: {x_m: 0.50, y_m: 0.30, heading_rad: 1.5708}
