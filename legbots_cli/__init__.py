"""legbots: reproduce robot behaviour-coordination and learning papers in PyBullet."""

__version__ = "0.1.0"
