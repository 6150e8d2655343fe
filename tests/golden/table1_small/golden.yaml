# NXT candle finder, subsumption and motor schema from 3 homes: contacts with walls and obstacles make single episodes
# sensitive (a 1 nm shift changed 2-3 of 12 times to target), so half the episodes must agree within a physical
# tolerance; a changed sensor releaser changes most of them (tests/golden/README.md).
tables: [episodes]
alpha: 0.01
default: {atol: 0.0, rtol: 0.0, min_share: 0.0}
metrics:
  episodes.duration_s: {atol: 1.0, min_share: 0.5, min_effect: 2.0}  # s; a 2 s systematic shift is a regression (finite in every episode, unlike the time to target)
  episodes.path_length_m: {atol: 0.05, min_share: 0.5}          # m
  episodes.mean_abs_turn_rate_rad_s: {atol: 0.05, min_share: 0.5}  # rad/s
  episodes.final_distance_m: {atol: 0.05, min_share: 0.5}       # m
  episodes.success: {atol: 0.0, min_share: 0.5}
  episodes.collisions: {atol: 0.0, min_share: 0.5}
  episodes.time_to_target_s: {atol: 1.0, min_share: 0.5}  # s (20 control periods; NaN agrees with NaN: not reached)
