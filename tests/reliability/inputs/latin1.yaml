name: café
task: toy
