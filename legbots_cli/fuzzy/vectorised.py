"""Batched numpy evaluator of a Mamdani `FisSpec`, numerically the same as scikit-fuzzy's ControlSystemSimulation.

It reproduces scikit-fuzzy 0.5's steps exactly, but over a batch of N input vectors at once:
1. clip each crisp input to its universe, fuzzify by linear interpolation of the term arrays (np.interp);
2. rule strength = min over its AND-ed terms; a term's cut = max over the rules that conclude it;
3. refine the output universe with the points where each clipped term crosses its cut level (scikit-fuzzy's
   `_interp_universe_fast`; for the convex output terms used here, at most one rising and one falling crossing);
4. aggregate max_k min(cut_k, mf_k) on the refined grid and take the exact piecewise-linear centroid
   (scikit-fuzzy's `defuzz.centroid`: segment areas and moments).
Duplicate grid points (which scikit-fuzzy removes with union1d) are zero-width segments here and add nothing.
Output terms must be convex (rise, plateau, fall), which `VectorisedFis` checks.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.fuzzy.spec import FisSpec

_EPS = np.finfo(float).eps


class VectorisedFis:
    """Evaluate a FisSpec on arrays: `fis(**{name: array})` -> array of crisp outputs."""

    def __init__(self, spec: FisSpec) -> None:
        self.spec = spec
        self.in_names = spec.input_names()
        self._inputs = {v.name: v for v in spec.inputs}
        out = spec.output
        self.x = np.asarray(out.universe, dtype=np.float64)
        self.out_terms = tuple(t for t in out.terms if any(r.then == t for r in spec.rules))
        self.mfs = [np.asarray(out.terms[t], dtype=np.float64) for t in self.out_terms]
        self.peaks = []
        for t, mf in zip(self.out_terms, self.mfs):
            p = int(np.argmax(mf))
            q = len(mf) - 1 - int(np.argmax(mf[::-1]))  # last index of the maximum
            if np.any(np.diff(mf[: p + 1]) < 0) or np.any(np.diff(mf[q:]) > 0) or np.any(mf[p:q + 1] != mf[p]):
                raise ValueError(f"output term {t!r} is not convex; the vectorised evaluator needs convex terms")
            self.peaks.append((p, q))
        # rules grouped by consequent term index
        self.rules = [(tuple(r.when), self.out_terms.index(r.then)) for r in spec.rules]

    def memberships(self, name: str, values: np.ndarray) -> dict[str, np.ndarray]:
        """Degree of each term of input `name` for crisp values (clipped to the universe, as scikit-fuzzy)."""
        v = self._inputs[name]
        u = np.asarray(v.universe, dtype=np.float64)
        x = np.clip(np.asarray(values, dtype=np.float64), u.min(), u.max())
        return {t: np.interp(x, u, mf, left=0.0, right=0.0) for t, mf in v.terms.items()}

    def cuts(self, inputs: dict[str, np.ndarray]) -> np.ndarray:
        """(K, N) activation level of each used output term."""
        n = np.broadcast(*[np.asarray(inputs[k]) for k in self.in_names]).shape
        mu = {k: self.memberships(k, np.broadcast_to(np.asarray(inputs[k], dtype=np.float64), n))
              for k in self.in_names}
        cut = np.full((len(self.out_terms),) + n, np.nan)
        for when, k in self.rules:
            strength = mu[when[0][0]][when[0][1]]
            for var, term in when[1:]:
                strength = np.fmin(strength, mu[var][term])
            cut[k] = strength if np.all(np.isnan(cut[k])) else np.fmax(cut[k], strength)
        return cut

    def _crossings(self, k: int, c: np.ndarray) -> np.ndarray:
        """(N, 2) refined-grid points where term k crosses level c (a universe point where it does not)."""
        x, mf = self.x, self.mfs[k]
        p, q = self.peaks[k]
        m = len(x)
        # rising side: first j <= p with mf[j] >= c; the crossing segment is (j-1, j)
        j = np.searchsorted(mf[: p + 1], c, side="left")
        i = np.clip(j - 1, 0, m - 2)
        rise = x[i] + (c - mf[i]) * (x[i + 1] - x[i]) / np.where(mf[i + 1] != mf[i], mf[i + 1] - mf[i], 1.0)
        rise = np.where((j > 0) & (c > 0.0), rise, x[0])
        # falling side: last i >= q with mf[i] >= c; the crossing segment is (i, i+1)
        tail = mf[q:][::-1]  # non-decreasing
        cnt = len(tail) - np.searchsorted(tail, c, side="left")  # how many of mf[q:] are >= c
        i2 = np.clip(q + cnt - 1, 0, m - 2)
        fall = x[i2] + (c - mf[i2]) * (x[i2 + 1] - x[i2]) / np.where(mf[i2 + 1] != mf[i2],
                                                                      mf[i2 + 1] - mf[i2], 1.0)
        fall = np.where((q + cnt - 1 < m - 1) & (cnt > 0) & (c > 0.0), fall, x[-1])
        return np.stack([rise, fall], axis=-1)

    def __call__(self, **inputs: np.ndarray) -> np.ndarray:
        cut = self.cuts(inputs)  # (K, *n)
        shape = cut.shape[1:]
        cut = cut.reshape(len(self.out_terms), -1)
        n = cut.shape[1]
        if np.any(np.isnan(cut)):
            raise ValueError("an output term got no rule activation")
        extra = [self._crossings(k, cut[k]) for k in range(len(self.out_terms))]
        grid = np.concatenate([np.broadcast_to(self.x, (n, len(self.x)))] + extra, axis=1)
        grid.sort(axis=1)
        agg = np.zeros_like(grid)
        for k, mf in enumerate(self.mfs):
            np.maximum(agg, np.minimum(cut[k][:, None], np.interp(grid, self.x, mf)), out=agg)
        return self._centroid(grid, agg).reshape(shape)

    @staticmethod
    def _centroid(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Row-wise exact centroid of piecewise-linear y(x), segment cases as in skfuzzy.defuzzify.centroid."""
        x1, x2, y1, y2 = x[:, :-1], x[:, 1:], y[:, :-1], y[:, 1:]
        w = x2 - x1
        skip = ((y1 == 0.0) & (y2 == 0.0)) | (w == 0.0)
        rect = y1 == y2
        tri2 = (y1 == 0.0) & (y2 != 0.0)
        tri1 = (y2 == 0.0) & (y1 != 0.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            gen_m = (2.0 / 3.0 * w * (y2 + 0.5 * y1)) / (y1 + y2) + x1
        moment = np.where(rect, 0.5 * (x1 + x2),
                          np.where(tri2, 2.0 / 3.0 * w + x1, np.where(tri1, 1.0 / 3.0 * w + x1, gen_m)))
        area = np.where(rect, w * y1, 0.5 * w * (y1 + y2))
        moment = np.where(skip, 0.0, moment)
        area = np.where(skip, 0.0, area)
        return (moment * area).sum(axis=1) / np.fmax(area.sum(axis=1), _EPS)
