"""Write the committed gait transition tables (gait/table.py) from complete cache folders, each verified first.

`python -m legbots_cli.tasks.gait_table --write [--cache runs/cache]`: for the grids the paper profile fills (the
`gait_learning` defaults, healthy and with leg 2 limp: experiments/hexapod_gait_learning.yaml and
gait_learning_fault.yaml), read the key's cache folder (a whole-feasible-set fill made on this machine), recompute
the verification sample here and write legbots_cli/gait/tables/<key>.parquet only when it agrees.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import asdict
from pathlib import Path

from legbots_cli.gait.cache import CACHE_VERSION, TransitionCache
from legbots_cli.gait.feasible import feasible_count
from legbots_cli.gait.table import TABLE_DIR, TransitionTable, canonical, content_sha, verify, write_table
from legbots_cli.gait.transition import TransitionSimulator
from legbots_cli.results.provenance import git_commit, package_versions
from legbots_cli.tasks.gait_learning import Params, sim_settings, transition_key

PAPER_FAULTS: tuple[tuple[int, ...], ...] = ((), (2,))  # the grids the paper profile fills: healthy, leg 2 limp


def build(cache_dir: Path, faults: tuple[int, ...], folder: Path = TABLE_DIR) -> str:
    """Write the table of the default settings with these faults from its complete cache folder, after the
    verification sample recomputed here agrees; returns a one-line summary (SystemExit naming the folder if not)."""
    params = Params(faults=list(faults))
    key = transition_key(params)
    cache = TransitionCache(cache_dir, key)
    if not cache.filled() or len(cache) < feasible_count():
        raise SystemExit(f"{cache.folder}: not a complete grid ({len(cache)} of {feasible_count()} pairs)")
    frame = canonical(cache.frame())
    meta = {
        "settings": asdict(sim_settings(params)),
        "faults": list(faults),
        "cache_version": CACHE_VERSION,
        "pybullet": package_versions().get("pybullet", ""),
        "made_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "verified_at_commit": str(git_commit(Path(__file__).resolve().parents[2])["git_commit"] or ""),
    }
    sim = TransitionSimulator(sim_settings(params), faults)
    try:
        check = verify(TransitionTable(key, frame, meta, content_sha(frame)), sim)
    finally:
        sim.close()
    if not check.passed:
        raise SystemExit(f"{cache.folder}: the cached grid disagrees with this machine's moves: {check}")
    meta["verified_sample"] = {"n_pairs": check.n_pairs, "identical": check.identical, "seed": check.seed}
    path = write_table(frame, key, meta, folder)
    mb = path.stat().st_size / 1e6
    return f"{path}: {len(frame)} pairs, {mb:.2f} MB; sample of {check.n_pairs} identical {check.identical:.3f}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m legbots_cli.tasks.gait_table", description=__doc__)
    ap.add_argument("--write", action="store_true", help="write the committed tables from the cache")
    ap.add_argument("--cache", type=Path, default=Path("runs/cache"), help="the folder holding gait_transitions/")
    ap.add_argument("--out", type=Path, default=TABLE_DIR, help="where the tables go")
    args = ap.parse_args(argv)
    if not args.write:
        ap.print_help()
        return 0
    for faults in PAPER_FAULTS:
        print(build(args.cache, faults, args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
