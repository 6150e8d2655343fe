# Five-legged sea-star robot (Prihastono et al. 2012, seed 000_c9ea17c6a866ab49.txt): the ONE geometry file read
# by the URDF generator (python -m legbots_cli.robots.seastar.urdf), the kinematics and the gait generator.
# The paper gives: five legs 72 deg apart named FC, FR, BR, BL, FL; 3 DoF per leg; the hip (base) joint reaches
# only -50..+50 deg; an ATmega1280 master board plus four ATmega164 slaves; HS-422 servos; at least 3 feet on the
# ground at every step. It gives NO dimension and NO mass: every such value below is marked `# assumption: ...`.
# Frames: body frame x forward (towards FC), y left, z up; its origin is the centre of the hip plane (the plane of
# the five hip-yaw axes' femur pivots). Units SI.

legs:
  names: [FC, FR, BR, BL, FL]                     # paper, "Mechanical Design"
  mount_angles_deg: [0.0, -72.0, -144.0, 144.0, 72.0]  # paper: 72 deg apart; FC forward, FR/BR right (-y), BL/FL left
  hip_radius_m: 0.090   # assumption: hip-yaw axis 9 cm from the centre (HS-422 lying radially at the rim of a 20 cm plate)
  coxa_m: 0.025         # assumption: hip-yaw axis to femur (pitch) axis, one servo horn bracket
  femur_m: 0.055        # assumption: femur pitch axis to knee axis, a short bracket so an HS-422 can hold the body
  tibia_m: 0.075        # assumption: knee axis to the foot-sphere centre

stance:
  height_m: 0.065       # assumption: foot-sphere centre below the hip plane when standing (belly ~5 cm clear of the floor)
  reach_m: 0.080        # assumption: horizontal hip-axis-to-foot distance at rest, radially outward (knee torque small)
  swing_height_m: 0.020 # assumption: foot lift at mid-swing, m (clears a 1.5 cm sill)
  max_stride_m: 0.050   # assumption: largest foot travel in the body frame during one stance (keeps hip yaw within +-50 deg with margin)

body:
  radius_m: 0.105       # assumption: 21 cm pentagon-like plate; an ATmega1280 board (Arduino-Mega size 102 x 53 mm) fits within r = 5.8 cm
  bottom_z_m: -0.022    # assumption: belly below the hip plane (lower plate under the five radial hip servos)
  top_z_m: 0.028        # assumption: top plate above the hip plane (boards and battery between the plates)
  mass_kg: 0.560        # assumption: 5 hip HS-422 (5 x 0.0455 kg) + two 3 mm aluminium plates (0.14 kg) + master and 4 slave boards (0.09 kg) + 4.8 V NiMH pack (0.10 kg)

links:
  coxa_mass_kg: 0.055   # assumption: hip bracket 0.010 kg + the femur's HS-422 0.0455 kg
  femur_mass_kg: 0.056  # assumption: femur bracket 0.010 kg + the knee's HS-422 0.0455 kg
  femur_com_fraction: 0.75  # assumption: the knee servo sits near the knee
  tibia_mass_kg: 0.015  # assumption: 2 mm aluminium strip
  link_width_m: 0.020   # assumption: bracket width (HS-422 case is 19.8 mm wide)
  foot_radius_m: 0.008  # assumption: rubber foot tip sphere; its centre is the kinematic leg tip
  foot_mass_kg: 0.003   # assumption
  foot_friction: 0.9    # assumption: rubber on floor

joints:                 # URDF angles: hip yaw relative to the leg's mount direction; femur + = link down (depression); knee + = tibia folds down
  hip_range_deg: [-50.0, 50.0]    # paper: "robot can only reach -50 deg to 50 deg"
  femur_range_deg: [-90.0, 90.0]  # assumption: HS-422 has ~180 deg of travel, centred on the horizontal femur
  knee_range_deg: [0.0, 170.0]    # assumption: the tibia folds down only (bracket stop at the straight leg)
  damping_n_m_s: 0.005            # assumption: gearbox viscous friction

servo:                  # Hitec HS-422 datasheet at 4.8 V
  torque_n_m: 0.324     # 3.3 kg*cm at 4.8 V = 0.033 kg*m * 9.81 m/s^2
  speed_rad_s: 4.987    # 60 deg in 0.21 s at 4.8 V = 1.0472 rad / 0.21 s
  position_gain: 0.4    # assumption: PyBullet POSITION_CONTROL gain (stiff hobby-servo tracking)
  velocity_gain: 1.0    # PyBullet default

gait:                   # the paper names no gait (it counts N = (2k-1)! possible ones); ours is a five-leg ripple
  period_s: 1.2         # assumption: one full cycle (every leg swings once), s; planned joint rates stay <= 4.4 rad/s, under the HS-422's 4.99
  swing_fraction: 0.35  # assumption: each leg swings 35 % of the cycle; offsets 1/5 apart, so 2 legs at most swing (3-4 stand)
  swing_order: [FC, BR, FL, FR, BL]  # assumption: pentagram order, so the two legs in the air are never neighbours

sensors:                # paper: three IR range finders (obstacle avoidance) and two light sensors "on different sides"
  rim_radius_m: 0.105   # assumption: sensors on the body plate's rim
  height_m: 0.100       # assumption: sensor axis height above the floor when standing (top plate, above the swinging femurs)
  ir_angles_deg: [45.0, 0.0, -45.0]   # assumption: ir_left, ir_front, ir_right on the front half, 45 deg apart
  light_angles_deg: [0.0, 0.0]        # assumption (issue 20): both light cells at the front of the rim, on the body's fore-aft axis,
                                      # either side of a thin vertical baffle ("on different sides" of it)
  light_axes_deg: [0.0, 0.0]          # assumption: both cells look straight ahead. With the cells on the fore-aft axis the distance to
                                      # the lamp and the angle off each axis are both smallest with the robot facing the lamp, so
                                      # eq. (9)'s larger reading is maximal at heading 0 at every distance (the paper: "rewarded when it
                                      # is faced toward the light source"). Before (9c-9d): cells at +-60 deg on the rim, axes splayed
                                      # +-20 deg, which made the larger reading peak 24-26 deg off the lamp.
  light_cos_power: 4.0                # assumption: directional gain cos^4 of the angle off the axis (half power 33 deg off axis: a photocell in a tube)
  light_baffle_cutoff_deg: 30.0       # assumption: the baffle shades the left cell from a lamp on the right (and the mirror), its lit share
                                      # 1 - tan|theta| / tan(30 deg), 0 beyond 30 deg: the left-right difference tells the lamp's side
