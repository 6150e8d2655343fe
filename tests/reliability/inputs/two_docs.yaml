name: two_docs
task: toy
---
name: other
