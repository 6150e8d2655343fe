"""Typed signals that cross rooms: what the sensors read (physics -> behaviours) and the sea-star's discrete body
commands (behaviours and task parameters -> the robot). Plain data, no project imports."""
