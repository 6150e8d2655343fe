name: toy_huge
task: toy
replicates: 100000000000000000000000
