name: quick_replicates_bool
task: toy
quick:
  replicates: yes
