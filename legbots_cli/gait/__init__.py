"""Hexapod gait state space: 729 leg states, feasible actions, transition simulator and cache."""
