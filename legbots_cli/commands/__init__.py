"""Command modules of the legbots CLI: thin wrappers that parse, call and print."""
