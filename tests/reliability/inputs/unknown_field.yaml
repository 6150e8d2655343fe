name: unknown_field
task: toy
replicate: 3
