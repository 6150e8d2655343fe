name: grid_scalar
task: toy
grid:
  mu: 1.0
