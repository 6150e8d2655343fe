"""A short seeded tripod walk in PyBullet moves the trunk forward by the planned distance and stays upright."""

import numpy as np
import pytest

from legbots_cli.tasks.hexapod_episode import WalkSpec, walk


def test_tripod_walk_moves_forward_upright():
    # T = 1.5 s, Ls = 0.08 m: plan V = Ls / (beta T) = 0.1067 m/s, 2 cycles = 3 s -> 0.32 m
    rec = walk(WalkSpec(gait="tripod", step_length_m=0.08, period_s=1.5, n_cycles=2, settle_s=0.3))
    s = rec.summary
    planned = rec.plan.speed_m_s * s["duration_s"]
    assert planned == pytest.approx(0.32)
    assert s["forward_m"] == pytest.approx(planned, rel=0.15)  # stated: 0.32 m +- 15 %
    assert abs(s["lateral_drift_m"]) < 0.02
    assert s["max_tilt_rad"] < 0.05 and not s["fell"]
    assert s["support_fraction"] > 0.95
    assert abs(s["mean_height_m"] - 0.088) < 0.005
    # feet really alternate: each tripod is off the ground about half the time
    off = 1 - rec.contacts.mean(axis=0)
    assert np.all(off > 0.3) and np.all(off < 0.6)
