name: toy_neg
task: toy
replicates: -1
