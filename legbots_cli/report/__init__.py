"""Report building: tables, curves, heatmaps, trajectories and paper values.

The one place the matplotlib backend is chosen: Agg (files only, no window), before any reporter imports pyplot."""

import matplotlib

matplotlib.use("Agg")
