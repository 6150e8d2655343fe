# NXT obstacle-avoidance Q-learning: the learning table (state, action, reward of every iteration) is a discrete
# record a last-digit change leaves whole; 3 rows in 4 must agree, and the trials' rewards and iterations too.
tables: [episodes, learning]
alpha: 0.01
default: {atol: 0.0, rtol: 0.0, min_share: 0.0}
metrics:
  episodes.iterations: {atol: 0.0, min_share: 0.75}
  episodes.collisions: {atol: 0.0, min_share: 0.75}
  episodes.path_length_m: {atol: 0.05, min_share: 0.75}  # m
  episodes.final_distance_m: {atol: 0.05, min_share: 0.75}  # m
  learning.state: {atol: 0.0, min_share: 0.75}
  learning.action: {atol: 0.0, min_share: 0.75}
  learning.reward: {atol: 0.0, min_share: 0.75}
  learning.q_delta: {atol: 1.0e-6, min_share: 0.75}
  episodes.total_reward: {atol: 0.5, min_share: 0.75, min_effect: 2.0}  # reward units (rewards are -2, -1, +1)
