"""Robot models: the Robot protocol (`base`), the legged-robot core (`legged/`) and one package per robot.

Importing this package loads no physics; a robot's controller module (`robots/<robot>/robot.py`) imports the World.
"""
