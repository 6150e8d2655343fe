# Hexapod tripod and wave gaits, walked open loop on the legs: robust physics. A 1 nm shift of the start pose moves
# the walked distance by < 1 mm and the speed by < 1 mm/s (tests/golden/README.md); a changed stroke or cycle moves
# them by centimetres. Agreement within a few millimetres is required of 3 units in 4.
tables: [episodes]
alpha: 0.01
default: {atol: 0.0, rtol: 0.0, min_share: 0.0}
metrics:
  episodes.forward_m: {atol: 0.01, min_share: 0.75}          # m
  episodes.forward_speed_m_s: {atol: 0.005, min_share: 0.75}  # m/s
  episodes.lateral_drift_m: {atol: 0.01, min_share: 0.75}    # m
  episodes.yaw_change_rad: {atol: 0.05, min_share: 0.75}     # rad
  episodes.max_tilt_rad: {atol: 0.02, min_share: 0.75}       # rad
  episodes.mean_height_m: {atol: 0.002, min_share: 0.75}     # m
  episodes.support_fraction: {atol: 0.05, min_share: 0.75}
  episodes.fallen: {atol: 0.0, min_share: 1.0}
