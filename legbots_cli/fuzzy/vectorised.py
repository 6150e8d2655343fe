"""Batched numpy evaluator of a Mamdani `FisSpec`, numerically the same as scikit-fuzzy's ControlSystemSimulation.

It reproduces scikit-fuzzy 0.5's steps exactly, but over a batch of N input vectors at once:
1. clip each crisp input to its universe, fuzzify by linear interpolation of the term arrays (np.interp);
2. rule strength = min over its AND-ed terms; a term's cut = max over the rules that conclude it;
3. refine the output universe with the points where each clipped term crosses its cut level (scikit-fuzzy's
   `_interp_universe_fast`; for the convex output terms used here, at most one rising and one falling crossing);
4. aggregate max_k min(cut_k, mf_k) on the refined grid and take the exact piecewise-linear centroid
   (scikit-fuzzy's `defuzz.centroid`: segment areas and moments). The sums over the plain universe are two
   dot products (they are linear in the heights); each refinement point then swaps its universe segment for
   sub-segments, so no per-row grid is ever built.
Duplicate grid points (which scikit-fuzzy removes with union1d) are zero-width segments here and add nothing.
Agreement with scikit-fuzzy is to rounding (~1e-15), tested against ControlSystemSimulation.
Output terms must be convex (rise, plateau, fall), which `VectorisedFis` checks.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.fuzzy.spec import FisSpec

_EPS = np.finfo(float).eps
CHUNK: int = 2048  # rows per defuzzification chunk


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
        for t, mf in zip(self.out_terms, self.mfs, strict=True):
            p = int(np.argmax(mf))
            q = len(mf) - 1 - int(np.argmax(mf[::-1]))  # last index of the maximum
            if np.any(np.diff(mf[: p + 1]) < 0) or np.any(np.diff(mf[q:]) > 0) or np.any(mf[p : q + 1] != mf[p]):
                raise ValueError(f"output term {t!r} is not convex; the vectorised evaluator needs convex terms")
            self.peaks.append((p, q))
        # contiguous support [lo, hi) of each output term on the universe
        self.support = []
        for mf in self.mfs:
            nz = np.flatnonzero(mf > 0)
            self.support.append((int(nz[0]), int(nz[-1]) + 1) if nz.size else (0, 0))
        self.mf_table = np.stack(self.mfs)  # (K, M)
        # per universe segment, the terms non-zero at either end (padded with a zero dummy term K)
        k_n = len(self.mfs)
        self.mf_ext = np.vstack([self.mf_table, np.zeros(len(self.x))])
        seg_nz = (self.mf_table[:, :-1] > 0) | (self.mf_table[:, 1:] > 0)  # (K, M-1)
        width = max(1, int(seg_nz.sum(axis=0).max()))
        self.seg_terms = np.full((len(self.x) - 1, width), k_n, dtype=np.intp)
        for i in range(len(self.x) - 1):
            ks = np.flatnonzero(seg_nz[:, i])
            self.seg_terms[i, : ks.size] = ks
        self.seg_terms_t = np.ascontiguousarray(self.seg_terms.T)  # (J, M-1)
        # rising parts mf[:p+1] and reversed falling parts mf[q:][::-1] of all terms, each lifted by 2k so that
        # one searchsorted finds every term's crossing (memberships lie in [0, 1])
        self.lift = 2.0 * np.arange(k_n)[:, None]
        rises = [mf[: p + 1] + 2.0 * k for k, (mf, (p, q)) in enumerate(zip(self.mfs, self.peaks, strict=True))]
        tails = [mf[q:][::-1] + 2.0 * k for k, (mf, (p, q)) in enumerate(zip(self.mfs, self.peaks, strict=True))]
        self.rise_all, self.tail_all = np.concatenate(rises), np.concatenate(tails)
        self.rise_off = np.cumsum([0] + [len(r) for r in rises[:-1]])[:, None]
        self.tail_off = np.cumsum([0] + [len(t) for t in tails[:-1]])[:, None]
        self.tail_len = np.array([len(t) for t in tails])[:, None]
        self.q_idx = np.array([q for _, q in self.peaks])[:, None]
        self.row_off = (np.arange(k_n) * len(self.x))[:, None]
        self._agg = np.empty((len(self.x), 0))
        # where a term has no crossing, a universe point (harmless duplicate) at the edge of its support:
        # L = last zero before the rise, R = first zero after the fall
        lo_i = np.array([max(lo - 1, 0) for lo, _ in self.support])
        hi_i = np.array([min(hi, len(self.x) - 1) for _, hi in self.support])
        self.rise_dummy, self.fall_dummy = self.x[lo_i][:, None], self.x[hi_i][:, None]
        # ordered terms: every rise of term k lies in [x[L_k], x[P_k]], every fall in [x[Q_k], x[R_k]]
        pk, qk = np.array([p for p, _ in self.peaks]), np.array([q for _, q in self.peaks])
        self.ordered = bool(np.all(pk[:-1] <= lo_i[1:]) and np.all(hi_i[:-1] <= qk[1:]))
        self._arange_k = np.arange(k_n)[None, :]  # flat index of term k's row in mf_table
        self.dx = np.diff(self.x)
        # centroid sums over the plain universe are linear in the heights: coefficient vectors
        w = np.diff(self.x)
        self.c_area = np.zeros(len(self.x))
        self.c_area[:-1] += 0.5 * w
        self.c_area[1:] += 0.5 * w
        self.c_moment = np.zeros(len(self.x))
        self.c_moment[:-1] += w * w / 6.0 + 0.5 * self.x[:-1] * w  # coefficient of y1
        self.c_moment[1:] += w * w / 3.0 + 0.5 * self.x[:-1] * w  # coefficient of y2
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
        mu = {
            k: self.memberships(k, np.broadcast_to(np.asarray(inputs[k], dtype=np.float64), n)) for k in self.in_names
        }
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
        rise = np.where((j > 0) & (c > 0.0), rise, self.rise_dummy)
        # falling side: last i >= q with mf[i] >= c; the crossing segment is (i, i+1)
        tail = mf[q:][::-1]  # non-decreasing
        cnt = len(tail) - np.searchsorted(tail, c, side="left")  # how many of mf[q:] are >= c
        i2 = np.clip(q + cnt - 1, 0, m - 2)
        fall = x[i2] + (c - mf[i2]) * (x[i2 + 1] - x[i2]) / np.where(mf[i2 + 1] != mf[i2], mf[i2 + 1] - mf[i2], 1.0)
        fall = np.where((q + cnt - 1 < m - 1) & (cnt > 0) & (c > 0.0), fall, x[-1])
        return np.stack([rise, fall], axis=-1)

    def _all_crossings(self, cut: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(n, K) rising and (n, K) falling refinement points of every term at once (same points as `_crossings` term by term)."""
        x, m = self.x, len(self.x)
        flat = self.mf_table.ravel()
        c = cut
        j = np.searchsorted(self.rise_all, c + self.lift, side="left") - self.rise_off  # (K, n)
        i = np.clip(j - 1, 0, m - 2)
        f0, f1 = flat[self.row_off + i], flat[self.row_off + i + 1]
        rise = x[i] + (c - f0) * (x[i + 1] - x[i]) / np.where(f1 != f0, f1 - f0, 1.0)
        rise = np.where((j > 0) & (c > 0.0), rise, self.rise_dummy)
        cnt = self.tail_len - (np.searchsorted(self.tail_all, c + self.lift, side="left") - self.tail_off)
        last_ge = self.q_idx + cnt - 1
        i2 = np.clip(last_ge, 0, m - 2)
        g0, g1 = flat[self.row_off + i2], flat[self.row_off + i2 + 1]
        fall = x[i2] + (c - g0) * (x[i2 + 1] - x[i2]) / np.where(g1 != g0, g1 - g0, 1.0)
        fall = np.where((last_ge < m - 1) & (cnt > 0) & (c > 0.0), fall, self.fall_dummy)
        return rise.T, fall.T

    def _refinement(self, cut: np.ndarray) -> np.ndarray:
        """(n, 2K) sorted refinement points. When the terms are ordered along the universe (checked at build),
        the rises and the falls are each already sorted, so a merge by counting replaces the sort."""
        rise, fall = self._all_crossings(cut)
        if not self.ordered:
            return np.sort(np.concatenate([rise, fall], axis=1), axis=1)
        k_n = rise.shape[1]
        pos_r = self._arange_k + (fall[:, None, :] < rise[:, :, None]).sum(axis=2)
        pos_f = self._arange_k + (rise[:, None, :] <= fall[:, :, None]).sum(axis=2)
        ex = np.empty((rise.shape[0], 2 * k_n))
        np.put_along_axis(ex, pos_r, rise, axis=1)
        np.put_along_axis(ex, pos_f, fall, axis=1)
        return ex

    def __call__(self, **inputs: np.ndarray) -> np.ndarray:
        cut = self.cuts(inputs)  # (K, *n)
        shape = cut.shape[1:]
        cut = cut.reshape(len(self.out_terms), -1)
        if np.any(np.isnan(cut)):
            raise ValueError("an output term got no rule activation")
        out = np.empty(cut.shape[1])
        for lo in range(0, cut.shape[1], CHUNK):  # chunks keep the (rows x grid) arrays in cache
            out[lo : lo + CHUNK] = self._defuzz(cut[:, lo : lo + CHUNK])
        return out.reshape(shape)

    def _defuzz(self, cut: np.ndarray) -> np.ndarray:
        """Centroid of the clipped-and-aggregated output for (K, n) cut levels.

        The centroid sums of a polyline are linear in its heights, so the sums over the plain universe are
        two dot products; each refinement point then replaces its universe segment by sub-segments."""
        x, m = self.x, len(self.x)
        n = cut.shape[1]
        # aggregated membership on the universe points: max_k min(cut_k, mf_k), only over each term's support
        if self._agg.shape[1] < n:  # reused buffer: a fresh multi-MB array per chunk costs page faults
            self._agg = np.empty((m, n))
        agg = self._agg[:, :n]  # universe-major: each term's support is a contiguous block of rows
        agg.fill(0.0)
        for k, (lo, hi) in enumerate(self.support):
            np.maximum(agg[lo:hi], np.minimum(cut[k][None, :], self.mfs[k][lo:hi, None]), out=agg[lo:hi])
        moment = self.c_moment @ agg
        area = self.c_area @ agg
        # refinement points (cut crossings), sorted, with their universe segment and aggregated height
        ex = self._refinement(cut)
        seg = np.clip(np.searchsorted(x, ex, side="right") - 1, 0, m - 2)
        # heights at the refinement points (linear within their segment) and at the segment ends, over only the
        # terms non-zero on that segment (the others are 0 there and cannot raise the max)
        terms = self.seg_terms_t[:, seg]  # (J, n, E)
        cut_ext = np.concatenate([cut, np.zeros((1, n))])
        c = cut_ext[terms, np.arange(n)[None, :, None]]
        lo_mf = self.mf_ext[terms, seg[None]]
        hi_mf = self.mf_ext[terms, seg[None] + 1]
        t = (ex - x[seg]) / self.dx[seg]
        at = np.minimum(c, lo_mf + t[None] * (hi_mf - lo_mf))
        lo_c, hi_c = np.minimum(c, lo_mf), np.minimum(c, hi_mf)
        ey, yl, yr = at[0], lo_c[0], hi_c[0]
        for j in range(1, terms.shape[0]):  # max over the few terms (a loop beats a reduce over a short axis)
            ey, yl, yr = np.maximum(ey, at[j]), np.maximum(yl, lo_c[j]), np.maximum(yr, hi_c[j])
        xl, xr = x[seg], x[seg + 1]  # the segment's universe ends (yl, yr = the aggregate there)
        same_prev = np.zeros(ex.shape, dtype=bool)
        same_prev[:, 1:] = seg[:, 1:] == seg[:, :-1]
        last = np.ones(ex.shape, dtype=bool)
        last[:, :-1] = ~same_prev[:, 1:]
        px = np.where(same_prev, np.roll(ex, 1, axis=1), xl)
        py = np.where(same_prev, np.roll(ey, 1, axis=1), yl)
        dm, da = self._segment(px, py, ex, ey)  # previous point -> refinement point
        tm, ta = self._segment(ex, ey, xr, yr)  # last refinement point of a segment -> its right end
        om, oa = self._segment(xl, yl, xr, yr)  # the universe segment they replace
        moment += dm.sum(axis=1) + np.where(last, tm - om, 0.0).sum(axis=1)
        area += da.sum(axis=1) + np.where(last, ta - oa, 0.0).sum(axis=1)
        return moment / np.fmax(area, _EPS)

    @staticmethod
    def _segment(x1: np.ndarray, y1: np.ndarray, x2: np.ndarray, y2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(moment * area, area) of the linear piece (x1, y1)-(x2, y2), as in skfuzzy.defuzzify.centroid.

        moment * area = w^2 (2 y2 + y1) / 6 + x1 w (y1 + y2) / 2 and area = w (y1 + y2) / 2 combine
        scikit-fuzzy's rectangle / triangle / trapezoid cases in one formula (zero-width or zero-height pieces
        add nothing, as scikit-fuzzy skips them)."""
        w = x2 - x1
        area = 0.5 * w * (y1 + y2)
        return w * w * (2.0 * y2 + y1) / 6.0 + x1 * area, area
