"""Robot models: geometry, controllers and (for the hexapod) kinematics."""

import legbots_cli.sim  # noqa: F401  (imports pybullet without its build banner)
