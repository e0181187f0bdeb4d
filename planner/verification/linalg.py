"""Small dense linear algebra of the verifier, batched over poses: systems of a few unknowns
(the 6 × 6 Gram matrices S Sᵀ of the structure matrices) solved in closed form, entry by entry
over the whole batch at once. numpy's batched `np.linalg.solve` calls LAPACK once per matrix,
which for 6 × 6 systems costs far more than the arithmetic; here each step is one array
operation over all the poses (tested against `np.linalg.solve` and scipy's Cholesky).
"""

from __future__ import annotations

import numpy as np


def spd_solve(G: np.ndarray, B: np.ndarray) -> np.ndarray:
    """X = G⁻¹ B for symmetric positive definite G (K, n, n) and B (K, n, m), by the Cholesky
    factorisation G = L Lᵀ and two triangular solves (only the lower triangle of G is read).
    Where G is not positive definite (numerically), X is NaN (never a silent wrong value)."""
    g = np.ascontiguousarray(np.moveaxis(np.asarray(G, dtype=float), 0, -1))  # (n, n, K)
    b = np.ascontiguousarray(np.moveaxis(np.asarray(B, dtype=float), 0, -1))  # (n, m, K)
    return np.moveaxis(_spd_solve_soa(g, b), -1, 0)


def _spd_solve_soa(g: np.ndarray, b: np.ndarray) -> np.ndarray:
    """`spd_solve` with the batch last: g (n, n, K), b (n, m, K) → (n, m, K)."""
    n = g.shape[0]
    L = np.zeros(g.shape)
    inv = np.empty((n,) + g.shape[2:])  # 1 / L_jj
    with np.errstate(invalid="ignore", divide="ignore"):
        for j in range(n):
            s = g[j, j] - np.einsum("kx,kx->x", L[j, :j], L[j, :j]) if j else g[j, j].copy()
            s[~(s > 0)] = np.nan  # not positive definite: NaN from here on
            L[j, j] = np.sqrt(s)
            inv[j] = 1.0 / L[j, j]
            for i in range(j + 1, n):
                r = g[i, j] - np.einsum("kx,kx->x", L[i, :j], L[j, :j]) if j else g[i, j]
                L[i, j] = r * inv[j]
        y = np.empty(b.shape)  # L y = b
        for i in range(n):
            r = b[i] - np.einsum("kx,kmx->mx", L[i, :i], y[:i]) if i else b[i]
            y[i] = r * inv[i]
        x = np.empty(b.shape)  # Lᵀ x = y
        for i in range(n - 1, -1, -1):
            r = y[i] - np.einsum("kx,kmx->mx", L[i + 1 :, i], x[i + 1 :]) if i < n - 1 else y[i]
            x[i] = r * inv[i]
    return x


def particular_tensions_of(S: np.ndarray, W: np.ndarray) -> np.ndarray:
    """The minimum-norm tensions Sᵀ (S Sᵀ)⁻¹ w of several wrenches per pose: S (K, r, n),
    W (K, r, m) → (K, n, m), with one factorisation of S Sᵀ per pose (NaN where S is rank
    deficient)."""
    s = np.ascontiguousarray(np.moveaxis(np.asarray(S, dtype=float), 0, -1))  # (r, n, K)
    r = s.shape[0]
    g = np.empty((r, r) + s.shape[2:])
    for i in range(r):
        for j in range(i + 1):
            g[i, j] = np.einsum("ck,ck->k", s[i], s[j])
    y = _spd_solve_soa(g, np.ascontiguousarray(np.moveaxis(np.asarray(W, dtype=float), 0, -1)))
    return np.moveaxis(np.einsum("ick,imk->cmk", s, y), -1, 0)
