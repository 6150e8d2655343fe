# Hexapod gait Q-learning: the 200 learning iterations keep their states and actions under a last-digit change, and
# their rewards agree within 0.01 (a fuzzy threshold crossed now and then moves one by up to 0.1); 3 in 4 must.
# The greedy walks after learning are chaotic (another CPU gives other walks), so they are tested for a systematic
# shift only: paired Wilcoxon, Holm, and a stated minimal effect.
tables: [episodes, learning]
alpha: 0.01
default: {atol: 0.0, rtol: 0.0, min_share: 0.0}
metrics:
  learning.reward: {atol: 0.01, min_share: 0.75}            # reward units (the fuzzy rewards lie in [-1, 1])
  learning.td_change: {atol: 0.01, min_share: 0.75}
  learning.state: {atol: 0.0, min_share: 0.75}
  learning.action: {atol: 0.0, min_share: 0.75}
  learning.explored_fraction: {atol: 1.0e-6, min_share: 0.75}
  episodes.explored_fraction: {atol: 1.0e-6, min_share: 0.75}
  episodes.distance_x_m: {min_share: 0.0, min_effect: 0.02}   # m: a 2 cm systematic change of the walked distance
  episodes.heading_change_rad: {min_share: 0.0, min_effect: 0.1}  # rad
