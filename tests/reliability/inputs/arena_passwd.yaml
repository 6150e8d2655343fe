name: arena_passwd
task: reach_target
params:
  arena: ../../../../../../etc/passwd
