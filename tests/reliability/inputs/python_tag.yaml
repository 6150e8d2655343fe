name: python_tag
task: !!python/object:os.system ls
