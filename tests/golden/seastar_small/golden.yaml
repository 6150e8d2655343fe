# Sea-star FQL, hybrid and competitive: a 1 nm shift moves the walking body by < 1 mm in 6 s; the rewards and counts
# stay whole. 3 episodes in 4 must agree within the stated tolerances.
tables: [episodes]
alpha: 0.01
default: {atol: 0.0, rtol: 0.0, min_share: 0.0}
metrics:
  episodes.reward: {atol: 0.5, min_share: 0.75}          # reward units (eq. (8)/(9) give -1, 0, +1 per iteration)
  episodes.reward_avoid: {atol: 0.5, min_share: 0.75}
  episodes.reward_search: {atol: 0.5, min_share: 0.75}
  episodes.collisions: {atol: 0.0, min_share: 0.75}
  episodes.iterations: {atol: 0.0, min_share: 0.75}
  episodes.path_length_m: {atol: 0.02, min_share: 0.75}   # m
  episodes.final_x_m: {atol: 0.01, min_share: 0.75}       # m
  episodes.final_y_m: {atol: 0.01, min_share: 0.75}       # m
  episodes.final_distance_m: {atol: 0.01, min_share: 0.75, min_effect: 0.02}  # m
