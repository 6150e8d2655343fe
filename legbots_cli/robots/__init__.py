"""Robot models: geometry, controllers and (for the hexapod) kinematics."""
