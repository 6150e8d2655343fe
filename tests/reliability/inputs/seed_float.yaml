name: seed_float
task: toy
seed: 1.5
