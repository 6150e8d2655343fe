"""Run directories: Parquet schemas, atomic writes, manifests and readers."""
