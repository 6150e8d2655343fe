"""Physics worlds, arenas and sensors: the only package besides robots that imports pybullet."""
