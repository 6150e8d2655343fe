# Same machine and versions: identical tables. Across machines the transition physics may differ in the last
# digits; the medians of rewards, TD changes, explored fraction and walked distance must stay within these bounds.
rtol: 0.1
atol: 0.05
tables: [episodes, learning]
