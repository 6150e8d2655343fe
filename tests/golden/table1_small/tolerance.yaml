# Same machine and versions give identical tables; across machines PyBullet's floating point may differ a little,
# so medians per condition must agree within 5 % or 0.5 (s, m, counts) - a change of mechanism moves them far more.
rtol: 0.05
atol: 0.5
tables: [episodes]
