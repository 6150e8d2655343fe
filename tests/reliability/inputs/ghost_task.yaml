name: ghost_task
task: ghost
