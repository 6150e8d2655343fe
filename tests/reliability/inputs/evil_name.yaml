name: "../../evil"
task: toy
