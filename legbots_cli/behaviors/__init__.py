"""Reactive behaviours as pure functions of sensor readings (no pybullet)."""

from legbots_cli.behaviors.avoid import AvoidSettings, avoid, avoid_vector
from legbots_cli.behaviors.noise import NoiseSettings, NoiseState, noise_update, noise_vector
from legbots_cli.behaviors.readings import Readings
from legbots_cli.behaviors.seek import SeekSettings, seek, seek_vector
from legbots_cli.behaviors.stop import StopSettings, stop
from legbots_cli.behaviors.wander import WanderSettings, WanderState, wander, wander_update, wander_vector

__all__ = [
    "AvoidSettings",
    "NoiseSettings",
    "NoiseState",
    "Readings",
    "SeekSettings",
    "StopSettings",
    "WanderSettings",
    "WanderState",
    "avoid",
    "avoid_vector",
    "noise_update",
    "noise_vector",
    "seek",
    "seek_vector",
    "stop",
    "wander",
    "wander_update",
    "wander_vector",
]
