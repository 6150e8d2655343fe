# Same code, seed and versions give bit-identical tables; the tolerance only absorbs cross-machine float drift
# of the physics (a different libm or CPU can change a foot contact by a step and shift a reading or a pose).
rtol: 0.05
atol: 0.1
tables: [episodes]
