"""The built-in plugins (NXT and hexapod tasks, their reporters and benchmarks), named by pyproject's entry points."""

from __future__ import annotations

from legbots_cli.contracts import BenchEntry, Plugin, TaskEntry

_QLEARN = TaskEntry(
    "legbots_cli.tasks.q_navigation", "legbots_cli.tasks.params.nxt:QNavigationParams", "legbots_cli.report.qlearning"
)

# Wicaksono et al. 2011 (seeds 001/002): the LEGO NXT two-wheeler
NXT = Plugin(
    tasks={
        "reach_target": TaskEntry(
            "legbots_cli.tasks.reach_target",
            "legbots_cli.tasks.params.nxt:ReachTargetParams",
            "legbots_cli.report.coordination",
        ),
        "q_avoid": _QLEARN,
        "q_search": _QLEARN,
        "q_navigation": _QLEARN,
    },
    benches={
        "sim": BenchEntry("legbots_cli.bench.sim:bench_nxt", quick=True),
        "learning": BenchEntry("legbots_cli.bench.learning:bench_learning", quick=True),
        "qlearning": BenchEntry("legbots_cli.bench.qlearning:bench_qlearning", quick=True),
        "table1": BenchEntry(
            "legbots_cli.bench.experiments:bench_experiment", {"name": "table1_coordination", "replicates": 10}
        ),
        "scaling": BenchEntry("legbots_cli.bench.scaling:bench_scaling"),
        "reproduce": BenchEntry("legbots_cli.bench.scaling:bench_reproduce", {"profile": "quick"}),
        "memory": BenchEntry("legbots_cli.bench.memory:bench_memory", {"profile": "quick", "workers": 2}),
        "table2": BenchEntry(
            "legbots_cli.bench.experiments:bench_experiment", {"name": "table2_learning_rate", "replicates": 10}
        ),
        "multiverse": BenchEntry("legbots_cli.bench.multiverse:bench_multiverse"),
    },
)

# thesis 003: the SiWaReL hexapod
HEXAPOD = Plugin(
    tasks={
        "hexapod_walk": TaskEntry(
            "legbots_cli.tasks.hexapod_walk",
            "legbots_cli.tasks.params.hexapod:HexapodWalkParams",
            "legbots_cli.report.hexapod",
        ),
        "gait_learning": TaskEntry(
            "legbots_cli.tasks.gait_learning",
            "legbots_cli.tasks.params.hexapod:GaitLearningParams",
            "legbots_cli.report.gait_learning",
        ),
    },
    benches={
        "hexapod": BenchEntry("legbots_cli.bench.hexapod:bench_hexapod", quick=True),
        "rewards": BenchEntry("legbots_cli.bench.rewards:bench_rewards", quick=True),
        "gait": BenchEntry("legbots_cli.bench.experiments:bench_experiment", {"name": "hexapod_gait_learning"}),
        "gait-physics": BenchEntry("legbots_cli.bench.gait_physics:bench_gait_physics"),
        "gait-grid": BenchEntry("legbots_cli.bench.gait_grid:bench_gait_grid"),
    },
)

# Prihastono et al. 2012 (seed 000): the five-legged sea-star
SEASTAR = Plugin(
    tasks={
        "seastar_walk": TaskEntry(
            "legbots_cli.tasks.seastar_walk",
            "legbots_cli.tasks.params.seastar:SeastarWalkParams",
            "legbots_cli.report.seastar_gait",
        ),
        "seastar_nav": TaskEntry(
            "legbots_cli.tasks.seastar_nav",
            "legbots_cli.tasks.params.seastar:SeastarNavParams",
            "legbots_cli.report.seastar_nav",
        ),
    },
    benches={
        "seastar": BenchEntry("legbots_cli.bench.seastar:bench_seastar", quick=True),
        "seastar_fql": BenchEntry("legbots_cli.bench.seastar_fql:bench_fql"),
        "seastar-physics": BenchEntry("legbots_cli.bench.seastar_physics:bench_seastar_physics"),
    },
)

BUILTIN: dict[str, Plugin] = {
    "nxt": NXT,
    "hexapod": HEXAPOD,
    "seastar": SEASTAR,
}  # what pyproject.toml's entry points name
