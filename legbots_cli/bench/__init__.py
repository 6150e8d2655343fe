"""Benchmarks behind `legbots bench`; they write their figures to tables."""
