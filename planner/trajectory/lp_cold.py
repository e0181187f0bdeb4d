"""The jerk-limited stage's cold LP solvers beside warm highspy (`lp_highs`): CasADi's conic
(HiGHS through CasADi: the fallback of `jerk.jerk_limited`) and scipy's `linprog` (an
independent oracle for the tests)."""

from __future__ import annotations

import contextlib
import functools
import threading

import numpy as np


def dm_from_csc(A):
    """A CasADi DM from a scipy CSC matrix through its index arrays (ten times faster than
    `casadi.DM(A)`, which walks the scipy object)."""
    import casadi as ca

    A = A.tocsc(copy=True)
    A.sum_duplicates()  # canonical: sorted row indices, no duplicates
    return ca.DM(ca.Sparsity(A.shape[0], A.shape[1], A.indptr.tolist(), A.indices.tolist()), A.data.tolist())


@functools.cache
def casadi_guard():
    """What CasADi calls run under: nothing where its build makes symbolics thread-safe (the
    wheels of 3.8.2 are built with CASADI_WITH_THREADSAFE_SYMBOLICS), else one lock for all threads."""
    import casadi as ca

    if "CASADI_WITH_THREADSAFE_SYMBOLICS" in ca.CasadiMeta.compiler_flags():
        return contextlib.nullcontext()
    return threading.Lock()


def solve_lp_scipy(A, g, lba, uba, lbx, ubx, m_eq):
    """The same LP through scipy's HiGHS (an independent oracle for the CasADi path in tests)."""
    import scipy.sparse as sp
    from scipy.optimize import linprog

    A = sp.csr_matrix(A)
    eq = np.arange(m_eq)
    ineq = np.arange(m_eq, A.shape[0])
    up = ineq[np.isfinite(uba[ineq])]
    lo = ineq[np.isfinite(lba[ineq])]
    A_ub = sp.vstack([A[up], -A[lo]])
    b_ub = np.concatenate([uba[up], -lba[lo]])
    res = linprog(g, A_ub=A_ub, b_ub=b_ub, A_eq=A[eq], b_eq=uba[eq], bounds=list(zip(lbx, ubx)), method="highs")
    return res.x if res.status == 0 else None
