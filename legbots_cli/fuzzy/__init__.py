"""Fuzzy inference: scikit-fuzzy systems and their vectorised evaluator; the thesis reward systems."""
