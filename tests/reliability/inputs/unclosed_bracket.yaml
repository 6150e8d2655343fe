name: unclosed_bracket
task: toy
grid:
  mu: [0.0, 1.0
