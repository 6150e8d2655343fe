"""Task parameter models, importable without pybullet (config validates a file with them alone)."""
