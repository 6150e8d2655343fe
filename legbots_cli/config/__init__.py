"""Experiment, arena and robot configuration: pydantic models and YAML loading with file:line errors."""
