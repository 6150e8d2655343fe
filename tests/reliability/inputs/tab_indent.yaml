name: tab_indent
task: toy
params:
	n: 3
