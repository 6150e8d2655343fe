name: recursive_alias
task: toy
params: &p
  n: *p
