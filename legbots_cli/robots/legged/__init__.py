"""The legged-robot core shared by the hexapod and the sea-star: geometry parts, URDF builder, leg IK, support, leg states.

Nothing here imports pybullet at import time except `legged.body` (the World-backed readouts both bodies share).
"""
