"""Tabular reinforcement learning and action-selection policies (pure numpy)."""
