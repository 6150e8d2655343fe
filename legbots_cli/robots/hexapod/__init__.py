"""The SiWaReL hexapod of thesis 003: geometry, kinematics (eqs. 3.1-3.20), Table 5.1 states, gaits and controller."""
