name: replicates_true
task: toy
replicates: true
