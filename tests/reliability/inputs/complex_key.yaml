name: complex_key
task: toy
? [a, b]
: 1
