# Cluttered arena of the sea-star paper (Prihastono et al. 2012, seed 000, Figs. 9-10: "cluttered environment",
# wandering and reaching a light while avoiding obstacles). The figures are images missing from the text: this is a
# RECONSTRUCTED, plausible layout scaled to the robot (body 21 cm across, feet reach about 0.2 m from the centre,
# so a passage must be ~0.45 m wide). Obstacles 0.25 m high: above the IR sensors and the light sensors, so they
# are seen by the IR and they hide the light. The light is a candle-like source in the far corner; `light_path`
# scripts the paper's "moving light source, displaced manually" for the moving-light condition.
name: cluttered
description: "Reconstructed Figs. 9-10 arena: 2.4 x 2.0 m, six obstacles, light upper right, three homes"
size_x_m: 2.4
size_y_m: 2.0
wall_height_m: 0.3          # hardboard arena wall, m
wall_thickness_m: 0.02
ambient_light: 150.0        # light-sensor counts with the light hidden (dim room), 0..1024 scale; below eq. (9)'s 300
boxes:                      # every obstacle wider than the 0.23 m gap between two neighbouring feet, so the robot
                            # cannot straddle one (a 0.2 m cylinder wedges between two legs against the body rim)
  - {name: box_mid, x_m: 1.30, y_m: 1.00, size_x_m: 0.30, size_y_m: 0.30, height_m: 0.25}   # hides the light from home1
  - {name: box_low, x_m: 1.90, y_m: 0.45, size_x_m: 0.30, size_y_m: 0.50, height_m: 0.25, yaw_rad: 0.3}
  - {name: box_top, x_m: 0.80, y_m: 1.55, size_x_m: 0.40, size_y_m: 0.30, height_m: 0.25}
cylinders:
  - {name: cyl_a, x_m: 0.70, y_m: 0.95, radius_m: 0.15, height_m: 0.25}
  - {name: cyl_b, x_m: 1.40, y_m: 1.75, radius_m: 0.13, height_m: 0.25}
  - {name: cyl_c, x_m: 2.10, y_m: 0.90, radius_m: 0.13, height_m: 0.25}
candle:                     # the light stands 0.45-0.55 m from the walls: the robot can face it without the IR
                            # seeing a wall (the first layout's corner light kept obstacle avoidance active there)
  x_m: 1.90
  y_m: 1.45
  radius_m: 0.03            # a small lamp, m
  height_m: 0.10
  flame_above_m: 0.02       # bulb centre 0.12 m above the floor, near the light sensors' height
  light_at_1m: 400.0        # counts added on axis at 1 m (falls off as 1/d^2): a desk lamp; both side sensors (60 deg off
                            # axis) read 950 facing it from ~0.5 m, and it is seen (above ambient + noise) across the arena
homes:
  home1: {x_m: 0.35, y_m: 0.35, heading_rad: 0.6}    # bottom left, facing the arena's centre (about 1.9 m from the light)
  home2: {x_m: 0.35, y_m: 1.25, heading_rad: 0.0}    # middle left, facing +x towards box_mid
  home3: {x_m: 1.00, y_m: 0.45, heading_rad: 0.84}   # bottom middle, facing the light 1.35 m away with box_mid half in the way
light_path:                 # moving light: carried right, down towards cyl_c, inwards above box_mid and back, slower than the robot
  waypoints:
    - {x_m: 2.15, y_m: 1.25}
    - {x_m: 1.70, y_m: 1.30}
  speed_m_s: 0.01           # a slow hand, m/s (the robot walks several times faster)
  start_s: 10.0             # the light stays put for the first 10 s
  loop: true
