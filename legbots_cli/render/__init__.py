"""Replay and video: re-simulate a stored unit with a per-control-step frame hook and write MP4 or GIF."""
