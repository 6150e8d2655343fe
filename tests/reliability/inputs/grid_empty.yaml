name: grid_empty
task: toy
grid:
  mu: []
