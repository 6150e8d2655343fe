name: dup_param
task: toy
params:
  n: 3
  n: 4
