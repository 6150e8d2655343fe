"""The values the Q-learning experiments assume where Wicaksono et al. (2011) are silent, as this run used them."""

from __future__ import annotations

from legbots_cli.config.arena import load_arena
from legbots_cli.report.base import RunData
from legbots_cli.tasks.params.nxt import ActionSpec
from legbots_cli.tasks.params.nxt import QNavigationParams as Params


def params(run: RunData) -> Params:
    """The first unit's resolved parameters (the grid knobs aside, the same for every unit), validated."""
    return run.params(Params)


def assumptions(run: RunData) -> list[str]:
    """One line per assumption, with this run's values."""
    p = params(run)

    def acts(specs: tuple[ActionSpec, ...]) -> str:
        return ", ".join(f"{a.name} (v {a.v}, omega {a.omega})" for a in specs)

    arena = load_arena(p.arena)
    single = p.lower_layers == "wander"
    return [
        f"Arena `{arena.name}` is a reconstruction (the paper's figure is an image): {arena.description}.",
        "States (sec. 3.1): near/far on the left and right sensor. Obstacle: ultrasonic range below "
        f"{p.us_near_cm} cm is near; below {p.us_very_near_cm} cm is very near (reward). Candle: light "
        f"reading above {p.light_near} counts is near, above {p.light_very_near} very near (reward); "
        + (
            f"stop (success) at {p.light_stop} counts"
            if not single
            else f"the candle reached (success) at {p.light_stop} counts"
            if p.goal == "candle"
            else f"(stop level {p.light_stop} counts unused: no stop behaviour, and the goal is the line)"
        )
        + ". The paper gives no thresholds.",
        "Rewards from 002 sec. 3.1 (with the minus signs): avoid +2 / -1 / -2 for no / one / both sensors very near; "
        "search +4 / -1 / -2 for both / one / neither very near.",
        f"Action sets (the paper lists none): avoid = {acts(p.avoid_actions)}; search = {acts(p.search_actions)} "
        "(fractions of the 0.50 m/s top wheel speed). The avoid set backs off only while turning: with the sec. 3.1 "
        "reward any step that is not very near earns +2, and in trial runs a straight reverse was learned as an "
        "endless retreat (the robot never passed the obstacle), while a set with no backing action left robots "
        "dithering in front of an obstacle that sat in the blind gap between the two ultrasonic cones.",
        f"Learning: Watkins Q-learning, alpha "
        f"{run.config.get('grid', {}).get('alpha') or p.alpha}, gamma {p.gamma}, "
        f"policy {p.policy} with {_tie_break(p)}, Q initialised to {p.q_init}; one update per learning "
        f"iteration, an action held until the state changes or {p.iteration_s} s (sensing every "
        f"{p.control_period_s} s, the NXC loop pinging both ultrasonic sensors in turn); scope "
        f"{p.scope}: "
        + (
            "layer = the learned behaviour is released only in states 1-3, as the Fig. 7 pseudo-code of sec. 3.1 "
            "releases it (an obstacle near for avoid, the candle near for search); in state 0 "
            + (
                "only wander drives (lower_layers wander: the behaviour learned alone, as secs. 4.4-4.6 'Q "
                "learning is applied in ... behavior only'; no fixed avoid, stop or search target anywhere)"
                if single
                else "the fixed layers below it drive (lower_layers hierarchy, the full Fig. 7 robot of sec. 4.7: "
                "stop, search target, wander; wander only below a learned search target)"
            )
            + ", and Q(0, .) is learned from those hand-off iterations (a TD(0) value of the lower layers' policy)"
            if p.scope == "layer"
            else "alone = the learned behaviour acts in all four states, state 0 included (NOT the paper's: the "
            "Fig. 7 pseudo-code releases it only in states 1-3)"
        )
        + "; a transition ending at the candle (the stop reading) is terminal.",
        f"Trials: {p.n_trials} per robot, the Q-table kept between them; {_start(p)} "
        + (
            "Finishing the obstacle task = the axle crosses a goal line "
            f"{p.goal_distance_m} m ahead of home along the home heading"
            + (" (nothing else ends a trial as finished). " if single else ", or the stop behaviour fires. ")
            if p.goal == "line"
            else (
                "A trial succeeds when a light sensor reads the stop level at the candle (no stop behaviour drives). "
                if single
                else "A trial succeeds when the stop behaviour fires at the candle. "
            )
        )
        + f"A trial ends unfinished at {p.timeout_s} s, or when the robot is stuck against a wall or obstacle "
        f"(in contact for {p.stall_s} s while its axle moved less than {p.stall_m} m and it turned less "
        "than 0.3 rad: the experimenter lifts it).",
        "Collisions are contact onsets with walls or obstacles, checked once per control step. The ultrasonic "
        "model has the NXT 9846's minimum range (no echo from a surface nearer than 6 cm, e.g. when pressed "
        "against it); the robot reads an echo lost right after a near reading, or a side in contact ahead of the "
        "axle, as 0 cm, so a bump is very near and punished (-1 / -2).",
        (
            f"The one fixed behaviour, wander, as in the Table 1 robot: cruise {p.cruise_speed}, turn "
            f"+/-{p.wander_turn_max} redrawn every {p.wander_period_s} s."
            if single
            else f"Fixed behaviours (search target, stop, wander, and avoid for the baseline) as in the Table 1 "
            f"robot: cruise {p.cruise_speed}, avoid speed {p.avoid_speed} / turn "
            f"{p.avoid_turn}, search turn gain {p.seek_turn_gain}, wander turn "
            f"+/-{p.wander_turn_max} every {p.wander_period_s} s."
        ),
    ]


def _tie_break(p: Params) -> str:
    """The greedy tie-break of this run, with why (issue 30)."""
    if p.tie_break == "first":
        return (
            "ties broken to the first action in the action list's order (forward first; the order is ours): what "
            "the paper's NXC program implies (sec. 3.2: the behaviour is written in NXC, whose natural greedy "
            "choice is an argmax loop `if (Q[s][i] > best)` that keeps the first maximum; a random tie-break "
            "needs code the text never mentions). With all Q entries 0 at the start, the first action in a new "
            "state is forward (alternative: tie_break random)"
        )
    return "ties broken uniformly at random (alternative: tie_break first, the NXC argmax's first maximum)"


def _start(p: Params) -> str:
    """Where a trial starts (issue 30: in front of the obstacle, so the first actions can reach very near)."""
    jitter = f"(jitter {p.pose_jitter_xy_m} m / {p.pose_jitter_yaw_rad} rad std)"
    ahead = p.start_ahead_m
    if ahead is None:
        return f"the robot is put back at its home pose {jitter} for each trial."
    return (
        f"each trial starts at a pose drawn from the unit's generator: {ahead[0]}-{ahead[1]} m ahead of the home "
        f"along its heading (uniform), +/-{p.start_lateral_m} m sideways and +/-{p.start_yaw_rad} "
        f"rad of heading (uniform), then {jitter}: in front of the obstacle, already 'near', so the learner's "
        "first actions can reach 'very near' (the paper's robots bump before they learn: 'Before robot learns, it "
        "will bump to the obstacles sometime', sec. 4.5). The goal line stays measured from the home."
    )
