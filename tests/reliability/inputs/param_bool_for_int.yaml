name: param_bool_for_int
task: toy
params:
  n: true
