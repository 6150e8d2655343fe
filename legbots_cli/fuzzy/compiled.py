"""A Mamdani `FisSpec` compiled with numba: scikit-fuzzy's ControlSystemSimulation steps, row by row, in machine code.

The kernel does per input row exactly what scikit-fuzzy 0.5 does for one `compute()` (thesis 003 §5.3 uses its
MATLAB counterpart): clip each crisp input to its universe and fuzzify it by linear interpolation; rule strength
= min over its AND-ed terms, a term's cut = max over the rules that conclude it; add to the output universe the
points where each term crosses its cut (`_interp_universe_fast`, `>=` test, `>` at a zero cut), sorted and
de-duplicated (`np.union1d`); aggregate max_k min(cut_k, mf_k) on that grid (`interp_membership`); centroid by
scikit-fuzzy's own segment formulas (`defuzz.centroid`: rectangle, rising and falling triangle, trapezoid). So it
agrees with scikit-fuzzy to rounding, for any membership shapes (tested against ControlSystemSimulation).

Work skipped because it cannot change a bit of the result: the aggregation walks only the stretch of the output
universe where some term with a positive cut is non-zero (outside it every centroid piece is 0 and skfuzzy's
formulas skip it), and at each point looks only at the terms non-zero there (a zero membership adds min(cut, 0) = 0
to the max). The sums run in the same order as a walk of the whole universe.

A system's tables are packed once into one float64 and one int64 array (`CompiledFis.tables`), with a float64
workspace, so one evaluation is a single compiled call with scalar inputs (`CompiledFis.one`, `evaluate_one`),
allocating nothing; a batch (`CompiledFis.rows`) runs the same row kernel over its rows.

Agreement, stated and tested (tests/fuzzy/test_compiled.py): one call and a batch run the same kernel, so they are
equal bit for bit on one machine. Against the numpy implementation (`fuzzy/vectorised.py`) and scikit-fuzzy the
compiled kernel agrees within `REFERENCE_ATOL`, not bit for bit: LLVM compiles it for the host CPU and numpy picks
its SIMD kernels at run time, so the last bits depend on the CPU (seen: up to 3e-15 on 95 % of 4000 rewards on an
AMD EPYC, identical on an Intel Xeon).
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

from legbots_cli.fuzzy.spec import FisSpec

_EPS = float(np.finfo(float).eps)
REFERENCE_ATOL: float = 1e-12  # |compiled - numpy or scikit-fuzzy| bound on any CPU, reward units
MAX_INPUTS: int = 6  # inputs a single compiled call takes (the 6-input reward has the most)
# the int64 header of the packed tables: sizes, then the offsets of each table in F, I and W (flat, row-major)
N_VARS, N_U, N_T, N_RULES, WIDTH, K_OUT, M = 0, 1, 2, 3, 4, 5, 6
F_IN_U, F_IN_MF, F_XO, F_MFO = 7, 8, 9, 10
I_IN_LEN, I_RULE_VAR, I_RULE_TERM, I_RULE_OUT, I_SCAN, I_SEG_N, I_SEG_K = 11, 12, 13, 14, 15, 16, 17
W_MU, W_CUT, W_CX = 18, 19, 20
F_ZERO_CROSS, I_ZERO_CROSS_N = 21, 22
_HEADER: int = 24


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


@numba.njit(cache=True, inline="always")
def _fuzzify(F: np.ndarray, I: np.ndarray, W: np.ndarray) -> None:  # noqa: E741
    """Step 1: the membership of each input in each of its terms (np.interp per term), into W[mu]."""
    n_vars, n_u, n_t = I[N_VARS], I[N_U], I[N_T]
    o_u, o_mf, o_len, o_mu = I[F_IN_U], I[F_IN_MF], I[I_IN_LEN], I[W_MU]
    for v in range(n_vars):  # fuzzify (clip to the universe first), np.interp per term on one bracket
        nv = I[o_len + v]
        ou = o_u + v * n_u
        omf = o_mf + v * n_t * n_u
        xv = min(max(W[v], F[ou]), F[ou + nv - 1])
        if xv <= F[ou]:
            for t in range(n_t):
                W[o_mu + v * n_t + t] = F[omf + t * n_u]
        elif xv >= F[ou + nv - 1]:
            for t in range(n_t):
                W[o_mu + v * n_t + t] = F[omf + t * n_u + nv - 1]
        else:
            # the bracket F[ou + lo] <= xv < F[ou + lo + 1] (what np.interp's search finds; the universe increases):
            # guessed as if evenly spaced, then stepped to the exact bracket
            lo = int((xv - F[ou]) / (F[ou + nv - 1] - F[ou]) * (nv - 1))
            lo = min(max(lo, 0), nv - 2)
            while lo > 0 and F[ou + lo] > xv:
                lo -= 1
            while lo < nv - 2 and F[ou + lo + 1] <= xv:
                lo += 1
            if F[ou + lo] == xv:
                for t in range(n_t):
                    W[o_mu + v * n_t + t] = F[omf + t * n_u + lo]
            else:
                for t in range(n_t):
                    fp = omf + t * n_u + lo
                    slope = (F[fp + 1] - F[fp]) / (F[ou + lo + 1] - F[ou + lo])
                    W[o_mu + v * n_t + t] = slope * (xv - F[ou + lo]) + F[fp]


@numba.njit(cache=True, inline="always")
def _fire_rules(I: np.ndarray, W: np.ndarray) -> None:  # noqa: E741
    """Step 2: each output term's cut, the max over its rules of the min over their antecedents, into W[cut]."""
    n_t, k_out = I[N_T], I[K_OUT]
    o_rv, o_rt, o_ro, o_mu, o_cut = I[I_RULE_VAR], I[I_RULE_TERM], I[I_RULE_OUT], I[W_MU], I[W_CUT]
    for k in range(k_out):
        W[o_cut + k] = -1.0  # no rule concludes it (yet)
    width = I[WIDTH]
    for q in range(I[N_RULES]):  # AND = min, accumulation = max
        s = 1.0
        for j in range(width):
            var = I[o_rv + q * width + j]
            if var < 0:
                break
            s = min(s, W[o_mu + var * n_t + I[o_rt + q * width + j]])
        k = I[o_ro + q]
        W[o_cut + k] = max(W[o_cut + k], s)


@numba.njit(cache=True, inline="always")
def _crossings(F: np.ndarray, I: np.ndarray, W: np.ndarray) -> tuple[int, int, int]:  # noqa: E741
    """Step 3: where each cut output term crosses its cut, sorted into W[cx]; (count, first, last universe point
    of the stretch where some term with a positive cut is non-zero; last < 0: none)."""
    k_out, m = I[K_OUT], I[M]
    o_xo, o_mfo, o_scan, o_cut, o_cx = I[F_XO], I[F_MFO], I[I_SCAN], I[W_CUT], I[W_CX]
    o_zc, o_zn = I[F_ZERO_CROSS], I[I_ZERO_CROSS_N]
    nc = 0
    i0, i1 = m, -1  # the stretch where some term with a positive cut is non-zero
    for k in range(k_out):  # where each term crosses its cut (_interp_universe_fast)
        c = W[o_cut + k]
        if c < 0.0:
            continue
        if c == 0.0:  # the term's own support edges, found once when packing (same formula, `>` test)
            for z in range(I[o_zn + k]):
                p = F[o_zc + k * m + z]
                j = nc  # insertion sort: few points
                while j > 0 and W[o_cx + j - 1] > p:
                    W[o_cx + j] = W[o_cx + j - 1]
                    j -= 1
                W[o_cx + j] = p
                nc += 1
            continue
        s0, s1 = I[o_scan + 2 * k], I[o_scan + 2 * k + 1]
        i0 = min(i0, s0)
        i1 = max(i1, s1)
        om = o_mfo + k * m
        a0 = F[om + s0] >= c
        for i in range(s0, s1):
            a1 = F[om + i + 1] >= c
            if a0 != a1:
                p = F[o_xo + i] + (c - F[om + i]) * (F[o_xo + i + 1] - F[o_xo + i]) / (F[om + i + 1] - F[om + i])
                j = nc
                while j > 0 and W[o_cx + j - 1] > p:
                    W[o_cx + j] = W[o_cx + j - 1]
                    j -= 1
                W[o_cx + j] = p
                nc += 1
            a0 = a1
    return nc, i0, i1


@numba.njit(cache=True, inline="always")
def _centroid(F: np.ndarray, I: np.ndarray, W: np.ndarray, nc: int, i0: int, i1: int) -> float:  # noqa: E741
    """Step 4: the centroid of the aggregated output (skfuzzy's pieces) over the universe and the crossings."""
    k_out, m = I[K_OUT], I[M]
    o_xo, o_mfo, o_scan, o_sn, o_sk = I[F_XO], I[F_MFO], I[I_SCAN], I[I_SEG_N], I[I_SEG_K]
    o_cut, o_cx = I[W_CUT], I[W_CX]
    # walk the union of the universe and the crossings in order (np.union1d), aggregating max_k min(cut_k, mf_k)
    # at each point (np.interp within its universe segment) and summing skfuzzy's centroid pieces
    o_y = o_cx + k_out * m  # aggregated membership at the universe points i0..i1: max_k min(cut_k, mf_k)
    for i in range(i0, i1 + 1):
        W[o_y + i] = 0.0
    for k in range(k_out):
        ck = W[o_cut + k]
        if ck > 0.0:  # a zero (or absent) cut cannot raise the max above 0
            om = o_mfo + k * m
            for i in range(I[o_scan + 2 * k], I[o_scan + 2 * k + 1] + 1):
                W[o_y + i] = max(W[o_y + i], min(ck, F[om + i]))
    sma, sa = 0.0, 0.0
    px, py = 0.0, 0.0
    npts = 0
    j = 0
    while j < nc and W[o_cx + j] < F[o_xo + i0]:
        j += 1  # crossings before the stretch: every piece there is 0
    for i in range(i0, i1 + 1):
        xi = F[o_xo + i]
        while j < nc and W[o_cx + j] < xi:
            xq = W[o_cx + j]
            j += 1
            if npts > 0 and xq == px:
                continue
            seg = i - 1
            xs = F[o_xo + seg]
            y = 0.0
            for jj in range(I[o_sn + seg]):
                k = I[o_sk + seg * k_out + jj]
                ck = W[o_cut + k]
                if ck > 0.0:  # a zero (or absent) cut cannot raise the max above 0
                    f0 = F[o_mfo + k * m + seg]
                    if xs == xq:
                        f = f0
                    else:
                        f = (F[o_mfo + k * m + seg + 1] - f0) / (xi - xs) * (xq - xs) + f0
                    y = max(y, min(ck, f))
            if npts > 0:
                sma, sa = _piece(px, py, xq, y, sma, sa)
            px, py = xq, y
            npts += 1
        while j < nc and W[o_cx + j] == xi:
            j += 1  # a duplicate of the universe point
        y = W[o_y + i]
        if npts > 0:
            sma, sa = _piece(px, py, xi, y, sma, sa)
        px, py = xi, y
        npts += 1
    return sma / max(sa, _EPS)


@numba.njit(cache=True)
def evaluate_row(F: np.ndarray, I: np.ndarray, W: np.ndarray) -> float:  # noqa: E741
    """The crisp output for the inputs in W[:MAX_INPUTS] (in `in_names` order); see the module docstring for the
    steps. Tables: F (float) and I (int, header first) as packed by CompiledFis; the rest of W is workspace.
    scan[k] = the first and one-past-last universe point where output term k can be non-zero or cross a level
    (its support and one point either side); seg_k[i, :seg_n[i]] = the output terms non-zero at point i or i + 1."""
    _fuzzify(F, I, W)
    _fire_rules(I, W)
    nc, i0, i1 = _crossings(F, I, W)
    if i1 < 0:
        return 0.0  # no term has a positive cut: every piece is 0 (skfuzzy: 0 / eps)
    return _centroid(F, I, W, nc, i0, i1)


@numba.njit(cache=True)
def _evaluate(xin: np.ndarray, F: np.ndarray, I: np.ndarray, W: np.ndarray) -> np.ndarray:  # noqa: E741
    """Crisp outputs of the rows of xin (n, V)."""
    n, n_vars = xin.shape
    out = np.empty(n)
    for r in range(n):
        for v in range(n_vars):
            W[v] = xin[r, v]
        out[r] = evaluate_row(F, I, W)
    return out


@numba.njit(cache=True)
def evaluate_one(
    x0: float,
    x1: float,
    x2: float,
    x3: float,
    x4: float,
    x5: float,
    F: np.ndarray,
    I: np.ndarray,  # noqa: E741
    W: np.ndarray,
) -> float:
    """One crisp output for inputs x0..x5 (in `in_names` order; those past the system's inputs are ignored),
    tables and workspace as `CompiledFis.tables`: one compiled call, no allocation."""
    W[0], W[1], W[2], W[3], W[4], W[5] = x0, x1, x2, x3, x4, x5
    return evaluate_row(F, I, W)


@numba.njit(cache=True)
def evaluate_one_norm(
    x0: float,
    x1: float,
    x2: float,
    x3: float,
    x4: float,
    x5: float,
    F: np.ndarray,
    I: np.ndarray,  # noqa: E741
    W: np.ndarray,
) -> float:
    """One crisp output of a 2-input system for inputs (x0, sqrt(x1^2 + ... + x5^2)): the Lambda reward's inputs
    (dx, Lambda of thesis 003 eq. 5.7), the norm in numpy's order of operations (equal to numpy's within
    REFERENCE_ATOL, not bit for bit on every CPU). Kept in
    this file with the kernel it calls, so numba's on-disk cache is invalidated together with it."""
    W[0] = x0
    W[1] = np.sqrt(x1**2 + x2**2 + x3**2 + x4**2 + x5**2)
    return evaluate_row(F, I, W)


class CompiledFis:
    """Evaluate a FisSpec: `fis(**{name: array})` -> array of crisp outputs (scalars give a 0-d array);
    `fis.one(x0, ...)` -> float for one input vector."""

    def __init__(self, spec: FisSpec) -> None:
        self.spec = spec
        self.in_names = spec.input_names()
        if len(self.in_names) > MAX_INPUTS:
            raise ValueError(f"{spec.name}: {len(self.in_names)} inputs, at most {MAX_INPUTS}")
        n_vars = len(spec.inputs)
        n_u = max(len(v.universe) for v in spec.inputs)
        n_t = max(len(v.terms) for v in spec.inputs)
        term_index = [{t: i for i, t in enumerate(v.terms)} for v in spec.inputs]
        var_index = {v.name: i for i, v in enumerate(spec.inputs)}
        in_u = np.zeros((n_vars, n_u))
        in_len = np.array([len(v.universe) for v in spec.inputs], dtype=np.int64)
        in_mf = np.zeros((n_vars, n_t, n_u))
        for i, v in enumerate(spec.inputs):
            u = np.asarray(v.universe, dtype=np.float64)
            in_u[i, : len(u)] = u
            for t, mf in v.terms.items():
                in_mf[i, term_index[i][t], : len(u)] = np.asarray(mf, dtype=np.float64)
        out = spec.output
        self.out_terms = tuple(t for t in out.terms if any(r.then == t for r in spec.rules))
        width = max(len(r.when) for r in spec.rules)
        rule_var = np.full((len(spec.rules), width), -1, dtype=np.int64)
        rule_term = np.zeros((len(spec.rules), width), dtype=np.int64)
        for q, r in enumerate(spec.rules):
            for j, (var, term) in enumerate(r.when):
                rule_var[q, j] = var_index[var]
                rule_term[q, j] = term_index[var_index[var]][term]
        rule_out = np.array([self.out_terms.index(r.then) for r in spec.rules], dtype=np.int64)
        xo = np.asarray(out.universe, dtype=np.float64)
        mfo = np.stack([np.asarray(out.terms[t], dtype=np.float64) for t in self.out_terms])
        k_out, m = mfo.shape
        scan = np.zeros((k_out, 2), dtype=np.int64)
        for k, mf in enumerate(mfo):
            nz = np.flatnonzero(mf > 0)
            if nz.size:
                scan[k] = (max(int(nz[0]) - 1, 0), min(int(nz[-1]) + 1, m - 1))
        seg_n = np.zeros(m, dtype=np.int64)
        seg_k = np.zeros((m, k_out), dtype=np.int64)
        for i in range(m):
            near = mfo[:, i] > 0 if i + 1 == m else (mfo[:, i] > 0) | (mfo[:, i + 1] > 0)
            ks = np.flatnonzero(near)
            seg_n[i] = ks.size
            seg_k[i, : ks.size] = ks
        zero_cross = np.zeros((k_out, m))  # where each term crosses a zero cut (the `>` test of skfuzzy)
        zero_cross_n = np.zeros(k_out, dtype=np.int64)
        for k, mf in enumerate(mfo):
            for i in range(int(scan[k, 0]), int(scan[k, 1])):
                if (mf[i] > 0.0) != (mf[i + 1] > 0.0):
                    x0, x1, f0, f1 = float(xo[i]), float(xo[i + 1]), float(mf[i]), float(mf[i + 1])
                    zero_cross[k, zero_cross_n[k]] = x0 + (0.0 - f0) * (x1 - x0) / (f1 - f0)  # as the kernel
                    zero_cross_n[k] += 1
        f_parts = [in_u.ravel(), in_mf.ravel(), xo, mfo.ravel(), zero_cross.ravel()]
        i_parts = [in_len, rule_var.ravel(), rule_term.ravel(), rule_out, scan.ravel(), seg_n, seg_k.ravel()]
        i_parts.append(zero_cross_n)
        w_sizes = [n_vars * n_t, k_out, k_out * m, m]  # mu, cut, crossings, aggregated membership
        header = np.zeros(_HEADER, dtype=np.int64)
        header[[N_VARS, N_U, N_T, N_RULES, WIDTH, K_OUT, M]] = (n_vars, n_u, n_t, len(spec.rules), width, k_out, m)
        header[[F_IN_U, F_IN_MF, F_XO, F_MFO, F_ZERO_CROSS]] = np.cumsum([0] + [a.size for a in f_parts])[:-1]
        header[[I_IN_LEN, I_RULE_VAR, I_RULE_TERM, I_RULE_OUT, I_SCAN, I_SEG_N, I_SEG_K, I_ZERO_CROSS_N]] = (
            _HEADER + np.cumsum([0] + [a.size for a in i_parts])[:-1]
        )
        header[[W_MU, W_CUT, W_CX]] = MAX_INPUTS + np.cumsum([0] + w_sizes)[:3]  # the membership follows cx
        self.F = np.ascontiguousarray(np.concatenate(f_parts), dtype=np.float64)
        self.I = np.ascontiguousarray(np.concatenate([header, *i_parts]), dtype=np.int64)
        self.W = np.zeros(MAX_INPUTS + sum(w_sizes))

    @property
    def tables(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(F, I, W): the packed float and int tables and the workspace that `evaluate_one` takes."""
        return self.F, self.I, self.W

    def one(self, *x: float) -> float:
        """The crisp output for one input vector, in `in_names` order."""
        pad = (0.0,) * (MAX_INPUTS - len(x))
        call: Any = evaluate_one  # a numba Dispatcher: its stub does not know the signature
        return call(*x, *pad, self.F, self.I, self.W)

    def rows(self, xin: np.ndarray) -> np.ndarray:
        """Outputs for an (n, inputs) float64 array, columns in `in_names` order (no argument checks)."""
        return _evaluate(xin, self.F, self.I, np.zeros_like(self.W))

    def __call__(self, **inputs: np.ndarray) -> np.ndarray:
        values = [inputs[k] for k in self.in_names]
        if all(
            isinstance(v, float | int | np.floating | np.integer) for v in values
        ):  # one evaluation: no broadcasting
            return np.asarray(self.one(*(float(v) for v in values)))
        arrays = np.broadcast_arrays(*[np.asarray(inputs[k], dtype=np.float64) for k in self.in_names])
        shape = arrays[0].shape
        xin = np.stack([a.ravel() for a in arrays], axis=1)
        return self.rows(np.ascontiguousarray(xin)).reshape(shape)
