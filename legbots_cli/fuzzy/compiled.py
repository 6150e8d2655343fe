"""A Mamdani `FisSpec` compiled with numba: scikit-fuzzy's ControlSystemSimulation steps, row by row, in machine code.

The kernel does per input row exactly what scikit-fuzzy 0.5 does for one `compute()` (thesis 003 §5.3 uses its
MATLAB counterpart): clip each crisp input to its universe and fuzzify it by linear interpolation; rule strength
= min over its AND-ed terms, a term's cut = max over the rules that conclude it; add to the output universe the
points where each term crosses its cut (`_interp_universe_fast`, `>=` test, `>` at a zero cut), sorted and
de-duplicated (`np.union1d`); aggregate max_k min(cut_k, mf_k) on that grid (`interp_membership`); centroid by
scikit-fuzzy's own segment formulas (`defuzz.centroid`: rectangle, rising and falling triangle, trapezoid). So it
agrees with scikit-fuzzy to rounding, for any membership shapes (tested against ControlSystemSimulation). One call
evaluates a batch; a single evaluation is a batch of one.
"""

from __future__ import annotations

import numba
import numpy as np

from legbots_cli.fuzzy.spec import FisSpec

_EPS = float(np.finfo(float).eps)


@numba.njit(cache=True, inline="always")
def _interp(x: float, xp: np.ndarray, fp: np.ndarray, n: int) -> float:
    """np.interp(x, xp[:n], fp[:n]) for x inside [xp[0], xp[n-1]]."""
    if x <= xp[0]:
        return fp[0]
    if x >= xp[n - 1]:
        return fp[n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if xp[mid] <= x:
            lo = mid
        else:
            hi = mid
    if xp[lo] == x:
        return fp[lo]
    slope = (fp[lo + 1] - fp[lo]) / (xp[lo + 1] - xp[lo])
    return slope * (x - xp[lo]) + fp[lo]


@numba.njit(cache=True)
def _evaluate(
    xin: np.ndarray,
    in_u: np.ndarray,
    in_len: np.ndarray,
    in_mf: np.ndarray,
    rule_var: np.ndarray,
    rule_term: np.ndarray,
    rule_out: np.ndarray,
    xo: np.ndarray,
    mfo: np.ndarray,
    scan: np.ndarray,
) -> np.ndarray:
    """Crisp outputs of the rows of xin (n, V); see the module docstring for the steps. scan[k] = the first and
    one-past-last universe segment where output term k can cross a level (its support and the segment before)."""
    n, n_vars = xin.shape
    n_terms_in = in_mf.shape[1]
    k_out, m = mfo.shape
    out = np.empty(n)
    mu = np.empty((n_vars, n_terms_in))
    cut = np.empty(k_out)
    cx = np.empty(k_out * m)
    for r in range(n):
        for v in range(n_vars):  # fuzzify (clip to the universe first)
            nv = in_len[v]
            xv = min(max(xin[r, v], in_u[v, 0]), in_u[v, nv - 1])
            for t in range(n_terms_in):
                mu[v, t] = _interp(xv, in_u[v], in_mf[v, t], nv)
        for k in range(k_out):
            cut[k] = -1.0  # no rule concludes it (yet)
        for q in range(rule_out.shape[0]):  # AND = min, accumulation = max
            s = 1.0
            for j in range(rule_var.shape[1]):
                if rule_var[q, j] < 0:
                    break
                s = min(s, mu[rule_var[q, j], rule_term[q, j]])
            k = rule_out[q]
            cut[k] = max(cut[k], s)
        nc = 0
        for k in range(k_out):  # where each term crosses its cut (_interp_universe_fast)
            c = cut[k]
            if c < 0.0:
                continue
            for i in range(scan[k, 0], scan[k, 1]):
                a0 = mfo[k, i] > c if c == 0.0 else mfo[k, i] >= c
                a1 = mfo[k, i + 1] > c if c == 0.0 else mfo[k, i + 1] >= c
                if a0 != a1:
                    p = xo[i] + (c - mfo[k, i]) * (xo[i + 1] - xo[i]) / (mfo[k, i + 1] - mfo[k, i])
                    j = nc  # insertion sort: few points
                    while j > 0 and cx[j - 1] > p:
                        cx[j] = cx[j - 1]
                        j -= 1
                    cx[j] = p
                    nc += 1
        # walk the union of the universe and the crossings in order (np.union1d), aggregating max_k min(cut_k,
        # mf_k) at each point (np.interp within its universe segment) and summing skfuzzy's centroid pieces
        sma, sa = 0.0, 0.0
        px, py = 0.0, 0.0
        npts = 0
        j = 0
        for i in range(m):
            while j < nc and cx[j] < xo[i]:
                xq = cx[j]
                j += 1
                if npts > 0 and xq == px:
                    continue
                seg = i - 1
                y = 0.0
                for k in range(k_out):
                    if cut[k] > 0.0:  # a zero (or absent) cut cannot raise the max above 0
                        f0 = mfo[k, seg]
                        if xo[seg] == xq:
                            f = f0
                        else:
                            f = (mfo[k, seg + 1] - f0) / (xo[seg + 1] - xo[seg]) * (xq - xo[seg]) + f0
                        y = max(y, min(cut[k], f))
                if npts > 0:
                    sma, sa = _piece(px, py, xq, y, sma, sa)
                px, py = xq, y
                npts += 1
            while j < nc and cx[j] == xo[i]:
                j += 1  # a duplicate of the universe point
            y = 0.0
            for k in range(k_out):
                if cut[k] > 0.0:
                    y = max(y, min(cut[k], mfo[k, i]))
            if npts > 0:
                sma, sa = _piece(px, py, xo[i], y, sma, sa)
            px, py = xo[i], y
            npts += 1
        out[r] = sma / max(sa, _EPS)
    return out


@numba.njit(cache=True, inline="always")
def _piece(x1: float, y1: float, x2: float, y2: float, sma: float, sa: float) -> tuple[float, float]:
    """Add one piece of skfuzzy.defuzzify.centroid (rectangle, rising / falling triangle, trapezoid)."""
    if (y1 == 0.0 and y2 == 0.0) or x1 == x2:
        return sma, sa
    if y1 == y2:
        moment, area = 0.5 * (x1 + x2), (x2 - x1) * y1
    elif y1 == 0.0:
        moment, area = 2.0 / 3.0 * (x2 - x1) + x1, 0.5 * (x2 - x1) * y2
    elif y2 == 0.0:
        moment, area = 1.0 / 3.0 * (x2 - x1) + x1, 0.5 * (x2 - x1) * y1
    else:
        moment = (2.0 / 3.0 * (x2 - x1) * (y2 + 0.5 * y1)) / (y1 + y2) + x1
        area = 0.5 * (x2 - x1) * (y1 + y2)
    return sma + moment * area, sa + area


class CompiledFis:
    """Evaluate a FisSpec: `fis(**{name: array})` -> array of crisp outputs (scalars give a 0-d array)."""

    def __init__(self, spec: FisSpec) -> None:
        self.spec = spec
        self.in_names = spec.input_names()
        n_u = max(len(v.universe) for v in spec.inputs)
        n_t = max(len(v.terms) for v in spec.inputs)
        self._term_index = [{t: i for i, t in enumerate(v.terms)} for v in spec.inputs]
        var_index = {v.name: i for i, v in enumerate(spec.inputs)}
        self.in_u = np.zeros((len(spec.inputs), n_u))
        self.in_len = np.array([len(v.universe) for v in spec.inputs], dtype=np.int64)
        self.in_mf = np.zeros((len(spec.inputs), n_t, n_u))
        for i, v in enumerate(spec.inputs):
            u = np.asarray(v.universe, dtype=np.float64)
            self.in_u[i, : len(u)] = u
            for t, mf in v.terms.items():
                self.in_mf[i, self._term_index[i][t], : len(u)] = np.asarray(mf, dtype=np.float64)
        out = spec.output
        self.out_terms = tuple(t for t in out.terms if any(r.then == t for r in spec.rules))
        width = max(len(r.when) for r in spec.rules)
        self.rule_var = np.full((len(spec.rules), width), -1, dtype=np.int64)
        self.rule_term = np.zeros((len(spec.rules), width), dtype=np.int64)
        for q, r in enumerate(spec.rules):
            for j, (var, term) in enumerate(r.when):
                self.rule_var[q, j] = var_index[var]
                self.rule_term[q, j] = self._term_index[var_index[var]][term]
        self.rule_out = np.array([self.out_terms.index(r.then) for r in spec.rules], dtype=np.int64)
        self.xo = np.asarray(out.universe, dtype=np.float64)
        self.mfo = np.stack([np.asarray(out.terms[t], dtype=np.float64) for t in self.out_terms])
        self.scan = np.zeros((len(self.out_terms), 2), dtype=np.int64)
        for k, mf in enumerate(self.mfo):
            nz = np.flatnonzero(mf > 0)
            if nz.size:
                self.scan[k] = (max(int(nz[0]) - 1, 0), min(int(nz[-1]) + 1, len(mf) - 1))

    def rows(self, xin: np.ndarray) -> np.ndarray:
        """Outputs for an (n, inputs) float64 array, columns in `in_names` order (no argument checks)."""
        return _evaluate(
            xin,
            self.in_u,
            self.in_len,
            self.in_mf,
            self.rule_var,
            self.rule_term,
            self.rule_out,
            self.xo,
            self.mfo,
            self.scan,
        )

    def __call__(self, **inputs: np.ndarray) -> np.ndarray:
        values = [inputs[k] for k in self.in_names]
        if all(
            isinstance(v, float | int | np.floating | np.integer) for v in values
        ):  # one evaluation: no broadcasting
            return self.rows(np.array([values], dtype=np.float64)).reshape(())
        arrays = np.broadcast_arrays(*[np.asarray(inputs[k], dtype=np.float64) for k in self.in_names])
        shape = arrays[0].shape
        xin = np.stack([a.ravel() for a in arrays], axis=1)
        return self.rows(np.ascontiguousarray(xin)).reshape(shape)
