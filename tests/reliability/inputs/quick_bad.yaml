name: quick_bad
task: toy
quick:
  params:
    n: 0
