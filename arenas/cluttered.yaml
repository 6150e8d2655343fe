# Cluttered arena of the sea-star paper (Prihastono et al. 2012, seed 000, Figs. 9-10: "cluttered environment",
# wandering and reaching a light while avoiding obstacles). The figures are images missing from the text: this is a
# RECONSTRUCTED, plausible layout scaled to the robot (body 21 cm across, feet reach about 0.2 m from the centre,
# so a passage must be ~0.45 m wide). Obstacles 0.25 m high: above the IR sensors and the light sensors, so they
# are seen by the IR and they hide the light. The light is a candle-like source in the far corner; `light_path`
# scripts the paper's "moving light source, displaced manually" for the moving-light condition.
name: cluttered
description: "Reconstructed Figs. 9-10 arena: 2.4 x 2.0 m, four obstacles (gaps >= 0.45 m), light upper right, three homes"
size_x_m: 2.4
size_y_m: 2.0
wall_height_m: 0.3          # hardboard arena wall, m
wall_thickness_m: 0.02
ambient_light: 150.0        # light-sensor counts with the light hidden (dim room), 0..1024 scale; below eq. (9)'s 300
boxes:                      # every obstacle either stands against a wall (no gap) or keeps >= 0.45 m to every wall and
                            # other obstacle (9c): the walking robot is 0.34 m across its feet (r = 0.17 m), so a
                            # narrower gap is a trap it presses into, not a passage (the first layouts had 0.23-0.30 m
                            # gaps on every route from home3 to the light: the light was unreachable)
  - {name: box_mid, x_m: 1.35, y_m: 0.95, size_x_m: 0.30, size_y_m: 0.30, height_m: 0.25}   # hides the light from home1/home3
  - {name: box_top, x_m: 0.95, y_m: 1.875, size_x_m: 0.40, size_y_m: 0.25, height_m: 0.25}  # against the top wall
  - {name: box_low, x_m: 1.80, y_m: 0.125, size_x_m: 0.40, size_y_m: 0.25, height_m: 0.25}  # against the bottom wall
cylinders:
  - {name: cyl_a, x_m: 0.62, y_m: 0.85, radius_m: 0.10, height_m: 0.25}   # 0.52 m from the left wall, 0.48 m from box_mid
candle:                     # the light stands 0.45-0.55 m from the walls: the robot can face it without the IR
                            # seeing a wall (the first layout's corner light kept obstacle avoidance active there)
  x_m: 1.90
  y_m: 1.45
  radius_m: 0.03            # a small lamp, m
  height_m: 0.10
  flame_above_m: 0.02       # bulb centre 0.12 m above the floor, near the light sensors' height
  light_at_1m: 360.0         # counts added on axis at 1 m, times the sea-star cells' cos^4 gain and baffle share, over 1/d^2
                            # (issue 20, chosen from the geometry before any pilot run): facing the lamp from home2 (cells
                            # 1.46 m from it) the larger reading is ~320 (eq. 9: 0), turned 25 deg away < 300 (-1); >= 800
                            # (+1) facing within ~0.85 m of the body centre, saturated (1023) within ~0.75 m. Arrival
                            # (issue 33): stop fires at >= 800 (seastar_nav's stop_on: light; registration 1 read a
                            # 0.3 m floor disc, arrive_radius_m). (9c had 100 with a bare cos
                            # gain, 9d 200, then 450 with the old splayed cells.)
homes:
  home1: {x_m: 0.35, y_m: 0.35, heading_rad: 0.6}    # bottom left, facing the arena's centre (about 1.9 m from the light)
  home2: {x_m: 0.35, y_m: 1.25, heading_rad: 0.0}    # middle left, facing +x; the light 1.56 m away in view past box_mid's top
                                                     # corner, box_top and cyl_a to either side of the way
  home3: {x_m: 1.00, y_m: 0.45, heading_rad: 0.84}   # bottom middle, facing the light 1.35 m away with box_mid half in the way
light_path:                 # moving light: carried down beside box_mid, up-left and back to the start, slower than the robot
  waypoints:                # (9c) stays >= 0.45 m from walls and obstacles so the robot can reach it anywhere on the path
    - {x_m: 1.95, y_m: 1.05}
    - {x_m: 1.70, y_m: 1.55}
  speed_m_s: 0.01           # a slow hand, m/s (the robot walks several times faster)
  start_s: 10.0             # the light stays put for the first 10 s
  loop: true
