"""Tasks: one module per episode loop, each exposing Params and run(unit, ctx)."""
