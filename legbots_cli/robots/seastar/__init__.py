"""The five-legged sea-star robot of Prihastono et al. (2012): geometry, URDF, kinematics, gait, controller, mounts."""
