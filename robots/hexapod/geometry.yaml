# SiWaReL hexapod (thesis 003, "SiWaReL", 2013): the ONE geometry file read by the URDF generator
# (python -m legbots_cli.robots.hexapod.urdf) and by legbots_cli/robots/hexapod/kinematics.py.
# Leg lengths, stance and the three Table 5.1 leg states come from fitting the thesis's own IK
# (eqs. 3.14-3.20) to all 54 joint values of Table 5.1 (python -m legbots_cli.robots.hexapod.fit_table51);
# the table fixes only ratios, so the scale is set by stance_height_m (see below). Fitted values are
# rounded to 0.1 mm; the residuals against Table 5.1 are printed by the fit and checked by the tests.

legs:
  mount_angles_deg: [30.0, 90.0, 150.0, -150.0, -90.0, -30.0]  # legs 1..6: Table 5.1 state-1 theta_i1 (rad 0.5236 .. -0.5236)
  coxa_m: 0.0250    # l0, fitted (Table 5.1)
  femur_m: 0.0740   # l1, fitted (Table 5.1)
  tibia_m: 0.1140   # l2, fitted (Table 5.1)

stance:
  height_m: 0.0800        # foot below the coxa/femur-axis plane; ASSUMPTION fixing the scale (Table 5.1 only fixes ratios): 8 cm suits 7-11 cm links of a GWS-servo build
  foot_reach_m: 0.0713    # fitted: horizontal distance from a leg's base P_i to its rest foot, radially outward
  step_length_m: 0.0800   # fitted: foot "front" (state 2) minus "back" (state 3) along the trunk's X' (forward) axis
  lifted_reach_m: 0.0713  # fitted: "lifted" (state 1) foot, horizontal distance from P_i (radially outward)
  lifted_z_m: -0.0200     # fitted: "lifted" foot height relative to the P_i plane (so 6 cm above the ground)

trunk:
  corner_radius_m: 0.0900  # ASSUMPTION: |P_i|, the hexagon's corner radius (thesis gives no size; 18 cm plate fits 6 servos)
  bottom_z_m: -0.0300      # ASSUMPTION: belly below the P_i plane (two 6 mm plates around upright servos, board under)
  top_z_m: 0.0180          # ASSUMPTION: top plate above the P_i plane
  mass_kg: 0.680           # ASSUMPTION: 2 plexiglass plates (0.30 kg, 6 mm, 1180 kg/m^3) + 6 coxa servos (0.28 kg) + boards (0.10 kg)

links:                     # per-leg links; masses are ASSUMPTIONS for 6 mm plexiglass plus the servo each carries
  coxa_mass_kg: 0.056      # bracket 0.010 kg + femur servo 0.046 kg (GWS S03T)
  femur_mass_kg: 0.067     # two plates 0.021 kg + tibia (knee) servo 0.046 kg
  femur_com_fraction: 0.70 # COM toward the knee, where the knee servo sits
  tibia_mass_kg: 0.016     # one 20 mm x 6 mm plexiglass strip
  link_width_m: 0.020      # ASSUMPTION: plate width of femur and tibia
  foot_radius_m: 0.0080    # ASSUMPTION: rubber tip sphere; its centre is the kinematic leg tip
  foot_mass_kg: 0.004
  foot_friction: 0.8       # ASSUMPTION: rubber tip on a floor (PyBullet multiplies it with the plane's 1.0)

joints:                    # thesis angle convention (Table 5.1): theta1 absolute in the trunk frame, theta2 femur depression, theta3 knee bend
  coxa_range_rad: [-1.5708, 1.5708]   # ASSUMPTION: 180 deg servo centred on the mount angle (range theta1 - mount)
  femur_range_rad: [-2.0000, 1.1000]  # ASSUMPTION: 178 deg servo span that admits Table 5.1's lifted -1.8928
  tibia_range_rad: [0.0000, 3.1000]   # ASSUMPTION: 178 deg servo span that admits Table 5.1's lifted 2.8055
  damping_n_m_s: 0.005                # ASSUMPTION: gearbox viscous friction (felt by a limp leg)

servo:                     # GWS 03T/STD/J, thesis section 2.1
  torque_n_m: 0.785        # 8 kg*cm at 6 V = 0.08 kg*m * 9.81 m/s^2
  speed_rad_s: 3.8785      # 60 deg in 0.27 s = 1.0472 rad / 0.27 s
  position_gain: 0.5       # ASSUMPTION: PyBullet POSITION_CONTROL gain (stiff hobby-servo tracking)
  velocity_gain: 1.0       # PyBullet default
