name: bad_name
task: toy
