name: bad_key_type
task: toy
1: 2
