# Same code, seed and versions give bit-identical tables; the tolerance only absorbs cross-machine float drift
# of the physics (a different libm or CPU can change a contact by a step and shift a time by one control period).
rtol: 0.05
atol: 0.1
tables: [episodes, learning]
