name: arena_secret
size_x_m: [s3cr3t-value]
size_y_m: 1
candle: {x_m: 0.5, y_m: 0.5}
homes: {h: {x_m: 0.2, y_m: 0.2, heading_rad: 0}}
unknown_s3cr3t_key: 1
