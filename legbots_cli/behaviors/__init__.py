"""Reactive behaviours as pure functions of sensor readings (no pybullet)."""
