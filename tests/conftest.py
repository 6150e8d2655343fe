"""Test setup: register the toy task used to exercise the runner without physics."""

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ["LEGBOTS_TASKS"] = "toy=tests.fixtures.toytask"
os.environ.setdefault("MPLBACKEND", "Agg")
