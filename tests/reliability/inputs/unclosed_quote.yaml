name: unclosed_quote
task: toy
title: "an unclosed title
params:
  n: 3
