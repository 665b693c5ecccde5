"""Figures (matplotlib, imported lazily; nothing is shown, figures are returned).

Each ``*_plot`` function returns a ``matplotlib.figure.Figure``; the caller
saves it (:meth:`flexsym.claims.ClaimContext.save_figure` or ``fig.savefig``).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

__all__ = ["pole_zero_plot", "loci_plot", "gain_sum_plot", "mode_shapes_plot"]


def _plt():
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _symlog_imag(ax, values):
    """Symmetric-log axes spanning the data with a margin (the range is several decades)."""
    values = np.asarray(values)
    values = values[np.isfinite(values)]
    top = max(1.0, float(np.max(np.abs(values))) if values.size else 1.0)
    lin = max(top * 1e-3, 1e-6)
    for axis, part in ((ax.xaxis, values.real), (ax.yaxis, values.imag)):
        m = max(float(np.max(np.abs(part))) if part.size else 0.0, lin) * 2.5
        (ax.set_xscale if axis is ax.xaxis else ax.set_yscale)("symlog", linthresh=lin)
        (ax.set_xlim if axis is ax.xaxis else ax.set_ylim)(-m, m)


def pole_zero_plot(zero_set, pole_set, title: str = "", log: bool = True):
    """Pole–zero pattern in the s-plane (Figs. 3.7–3.10 of [Thesis]_ style).

    ``zero_set`` and ``pole_set`` are :class:`flexsym.zeros.ZeroSet`; the double
    pole at s = 0 is drawn as well.  Symmetric-log axes when ``log``.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(4.8, 5.2))
    z = zero_set.s
    p = np.concatenate([pole_set.s, [0.0, 0.0]])
    ax.plot(p.real, p.imag, "x", color="tab:red", ms=8, mew=1.8, label="poles")
    ax.plot(z.real, z.imag, "o", mfc="none", color="tab:blue", ms=8, mew=1.5, label="zeros")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    if log:
        _symlog_imag(ax, np.concatenate([z, p]))
    ax.set_xlabel("Re s")
    ax.set_ylabel("Im s")
    ax.set_title(title or f"n = {zero_set.n}, x_j = {zero_set.x:g}")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def loci_plot(loci, plane: str = "s"):
    """Zero loci coloured by sensor position, in the s-plane or the λ-plane."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    xs = np.repeat(loci.x[:, None], loci.n, axis=1).ravel()
    lam = loci.lam.ravel()
    if plane == "s":
        r = np.sqrt(lam.astype(complex))
        pts = np.concatenate([r, -r, np.conj(r), -np.conj(r)])
        col = np.concatenate([xs] * 4)
        poles = np.concatenate([np.sqrt(loci.poles.astype(complex)) * s for s in (1, -1)])
        ax.set_xlabel("Re s")
        ax.set_ylabel("Im s")
    elif plane == "lambda":
        pts, col = np.concatenate([lam, np.conj(lam)]), np.concatenate([xs, xs])
        poles = loci.poles.astype(complex)
        ax.set_xlabel("Re λ")
        ax.set_ylabel("Im λ")
    else:
        raise ValueError(f"plane must be 's' or 'lambda', got {plane!r}")
    sc = ax.scatter(pts.real, pts.imag, c=col, s=3, cmap="viridis")
    ax.plot(poles.real, poles.imag, "x", color="tab:red", ms=7, mew=1.5, label="invariant poles")
    _symlog_imag(ax, pts)
    fig.colorbar(sc, ax=ax, label=f"sensor position x_j [{loci.beam.unit}]")
    ax.set_title(f"Zero loci, n = {loci.n} ({plane}-plane)")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def gain_sum_plot(beam, ns: Sequence[int] = (1, 2, 5, 10, 20, 50), points: int = 1201):
    """Σ K_i(x) against x for several n, with the level 1 of Theorem 3.1 part 3."""
    from .zeros import gain_sum

    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    x = np.linspace(0, beam.length, points)
    for n in ns:
        ax.plot(x, gain_sum(beam, n, x), label=f"n = {n}")
    ax.axhline(1, color="k", lw=0.8, ls="--")
    ax.set_xlabel(f"x_j [{beam.unit}]")
    ax.set_ylabel("Σ K_i = Σ Φ_i φ_i(x_j)")
    ax.set_title("Σ K_i > 1 ⇒ a non-minimum-phase zero (Theorem 3.1)")
    ax.legend(fontsize=8, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def mode_shapes_plot(count: int = 5, points: int = 801):
    """φ_1 … φ_count on [0, L] (2.17), from the stable float64 routine."""
    from .modes import mode_shape

    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.2))
    x = np.linspace(0, 1, points)
    for i in range(1, count + 1):
        ax.plot(x, mode_shape(i, x), label=f"φ_{i}")
    ax.set_xlabel("x / L")
    ax.set_ylabel("φ_i(x)")
    ax.set_title("Clamped-free mode shapes (2.17)")
    ax.legend(ncol=count, fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig
