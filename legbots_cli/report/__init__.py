"""Report building: tables, curves, heatmaps, trajectories and paper values."""
