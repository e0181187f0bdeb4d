"""HiGHS (`highspy`) as the jerk-limited stage's LP solver, kept warm between solves.

The sequential LPs of `planner.trajectory.jerk` share one constraint matrix; only the
objective and the bounds change between iterations and refinement rounds. So the model is
passed to HiGHS once, and each solve changes costs and bounds in place and re-runs the dual
simplex from the previous optimal basis (a warm start: a few pivots where a cold solve needs
hundreds). One `Highs` instance per LP, used by one thread at a time; HiGHS runs in one thread
(`threads = 1`), so the pivots, and with them the optimum on a degenerate face, are the same on
every run and for any number of compile threads.
"""

from __future__ import annotations

import numpy as np


class WarmLP:
    """min g·z subject to lba ≤ A z ≤ uba, lbx ≤ z ≤ ubx for a fixed sparse A (scipy)."""

    def __init__(self, A):
        import highspy

        A = A.tocsc(copy=True)
        A.sum_duplicates()
        m, n = A.shape
        self.m, self.n = m, n
        h = highspy.Highs()
        for key, value in (("output_flag", False), ("presolve", "off"), ("threads", 1), ("random_seed", 0)):
            h.setOptionValue(key, value)
        lp = highspy.HighsLp()
        lp.num_col_, lp.num_row_ = n, m
        lp.col_cost_ = np.zeros(n)
        lp.col_lower_, lp.col_upper_ = np.zeros(n), np.zeros(n)
        lp.row_lower_, lp.row_upper_ = np.zeros(m), np.zeros(m)
        lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
        lp.a_matrix_.num_col_, lp.a_matrix_.num_row_ = n, m
        lp.a_matrix_.start_ = A.indptr.astype(np.int32)
        lp.a_matrix_.index_ = A.indices.astype(np.int32)
        lp.a_matrix_.value_ = A.data.astype(float)
        h.passModel(lp)
        self._h, self._optimal = h, highspy.HighsModelStatus.kOptimal
        self._cols, self._rows = np.arange(n, dtype=np.int32), np.arange(m, dtype=np.int32)
        self.solves = 0

    def solve(self, g: np.ndarray, lba: np.ndarray, uba: np.ndarray, lbx: np.ndarray, ubx: np.ndarray) -> np.ndarray | None:
        """The optimal z, or None if HiGHS found none (infeasible, unbounded or stopped)."""
        h = self._h
        h.changeColsCost(self.n, self._cols, np.ascontiguousarray(g, dtype=float))
        h.changeColsBounds(self.n, self._cols, np.ascontiguousarray(lbx, dtype=float), np.ascontiguousarray(ubx, dtype=float))
        h.changeRowsBounds(self.m, self._rows, np.ascontiguousarray(lba, dtype=float), np.ascontiguousarray(uba, dtype=float))
        h.run()
        self.solves += 1
        if h.getModelStatus() != self._optimal:
            return None
        return np.array(h.getSolution().col_value, dtype=float)
