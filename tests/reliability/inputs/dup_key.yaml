name: dup_key
task: toy
grid:
  mu: [0.0]
grid:
  mu: [1.0]
