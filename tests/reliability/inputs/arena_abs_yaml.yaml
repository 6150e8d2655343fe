name: arena_abs_yaml
task: reach_target
params:
  arena: /etc/nonexistent/x.yaml
