"""Behaviour coordinators: subsumption, motor schema and hybrid nodes (pure)."""
