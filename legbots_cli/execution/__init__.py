"""Expansion of experiments into units and the executors that run them."""
