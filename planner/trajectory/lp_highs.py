"""HiGHS (`highspy`) as the jerk-limited stage's LP solver, kept warm between solves.

The sequential LPs of `planner.trajectory.jerk` share one constraint matrix; only the
objective and the bounds change between iterations and refinement rounds. So the model is
passed to HiGHS once, and each solve changes costs and bounds in place and re-runs the dual
simplex from the previous optimal basis (a warm start: a few pivots where a cold solve needs
hundreds). One `Highs` instance per LP, used by one thread at a time; HiGHS runs in one thread
(`threads = 1`), so the pivots, and with them the optimum on a degenerate face, are the same on
every run and for any number of compile threads.

A solve that ends without an optimum is repeated once from a fresh basis before it is
reported, so that "no solution" never rests on a basis carried over from another LP.

A warm and a cold solve need not stop at the same vertex: these LPs have nearly flat optimal
faces, and any vertex within HiGHS's optimality tolerance (dual feasibility 1e-7) counts as
optimal; which one a solve reaches depends on where it starts (measured on random spline ride
12: objectives up to 1e-5 apart, relative, ṡ² up to 3e-4). Tighter tolerances do not cure it:
at 1e-9 they still differ there, and at 1e-10 HiGHS fails (status unknown, warm and cold) on
the 1000-point LPs.
"""

from __future__ import annotations

import numpy as np


class WarmLP:
    """min g·z subject to lba ≤ A z ≤ uba, lbx ≤ z ≤ ubx for a fixed sparse A (scipy)."""

    def __init__(self, A, **options):
        """`options`: HiGHS options set after this module's own (output off, presolve off, one
        thread, seed 0)."""
        import highspy

        A = A.tocsc(copy=True)
        A.sum_duplicates()
        m, n = A.shape
        self.m, self.n = m, n
        h = highspy.Highs()
        for key, value in (("output_flag", False), ("presolve", "off"), ("threads", 1), ("random_seed", 0)):
            h.setOptionValue(key, value)
        for key, value in options.items():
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
        #: solves repeated cold because the warm one ended without an optimum
        self.cold_retries = 0
        #: HiGHS's model status of the last solve (a `highspy.HighsModelStatus`)
        self.status = None

    def solve(self, g: np.ndarray, lba: np.ndarray, uba: np.ndarray, lbx: np.ndarray, ubx: np.ndarray) -> np.ndarray | None:
        """The optimal z, or None if HiGHS found none (infeasible, unbounded or stopped), warm
        and then cold; `status` tells which."""
        h = self._h
        h.changeColsCost(self.n, self._cols, np.ascontiguousarray(g, dtype=float))
        h.changeColsBounds(self.n, self._cols, np.ascontiguousarray(lbx, dtype=float), np.ascontiguousarray(ubx, dtype=float))
        h.changeRowsBounds(self.m, self._rows, np.ascontiguousarray(lba, dtype=float), np.ascontiguousarray(uba, dtype=float))
        h.run()
        self.solves += 1
        if h.getModelStatus() != self._optimal:
            h.clearSolver()  # the same LP from a fresh basis: what a cold solve would say
            h.run()
            self.cold_retries += 1
        self.status = h.getModelStatus()
        if self.status != self._optimal:
            return None
        return np.array(h.getSolution().col_value, dtype=float)
