"""Figures (matplotlib, imported lazily; nothing is shown, figures are returned).

Each ``*_plot`` function returns a ``matplotlib.figure.Figure``; the caller
saves it (:meth:`flexsym.claims.ClaimContext.save_figure` or ``fig.savefig``).
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Sequence

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from .rootlocus import OpenLoop

__all__ = [
    "pole_zero_plot", "loci_plot", "gain_sum_plot", "mode_shapes_plot", "convergence_plot",
    "root_locus_plot", "bode_plot", "step_plot", "equalizer_plot", "step_bode_plot",
    "pole_map_plot", "mixsyn_trend_plot", "landscape_plot", "fem_convergence_plot",
    "spillover_sweep_plot", "stability_intervals_plot", "frequency_loci_plot",
    "study_histogram_plot", "study_map_plot",
]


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
    # one column per tracked branch: n for the beam, fewer for a family whose numerator has
    # lower degree (a cantilever's modal sum has n − 1 finite zeros)
    xs = np.repeat(loci.x[:, None], loci.lam.shape[1], axis=1).ravel()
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


def _controller_tf(controller):
    """A python-control TransferFunction of a MinimaxResult (ρ/σ) or of an LTI as given."""
    import control

    from .minimax import MinimaxResult

    if isinstance(controller, MinimaxResult):
        return control.tf(controller.rho, controller.sigma)
    return controller


# --------------------------------------------------------------------------
# the exact PDE (flexsym.exact)
# --------------------------------------------------------------------------


def convergence_plot(table):
    """Relative error of the n-mode zeros vs n (log scale), one line per exact zero.

    Figure for the convergence study of (3.8) of [Thesis]_ against the PDE.

    ``table`` is a :class:`flexsym.loci.ConvergenceTable`.
    """
    import mpmath

    from .loci import ConvergenceTable

    if not isinstance(table, ConvergenceTable):
        raise ValueError("table must be a ConvergenceTable")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, (z, kind) in enumerate(zip(table.exact, table.kinds)):
        errs = [max(table.rel_error[n][k], 1e-300) for n in table.n_values]
        ax.semilogy(table.n_values, errs, "o-",
                    label=f"λ{k + 1} = {mpmath.nstr(mpmath.re(z), 6)} ({kind})")
    ax.set_xlabel("number n of flexible modes")
    ax.set_ylabel("relative error of the nearest n-mode zero")
    ax.set_title(f"n-mode zeros vs the PDE, x = {table.x:g}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# root loci and responses (flexsym.leadlag)
# --------------------------------------------------------------------------


def root_locus_plot(loop: OpenLoop, K_max: float | None = None, *, title: str = "",
                    points: int = 400, arrows: bool = True, xlim=None, ylim=None):
    """Root locus of ``loop`` with departure-angle arrows at the jω-axis poles.

    Figs. 3.20–3.21 style.  The locus is drawn from the closed-loop roots on a
    log grid of K up to ``K_max`` (default: 10³ × the largest crossing gain or
    1e6).
    """
    from .rootlocus import crossing_gains, departure_angles

    plt = _plt()
    cg = crossing_gains(loop)
    if K_max is None:
        K_max = (cg[-1][0] * 1e3) if cg else 1e6
    Ks = np.geomspace(K_max * 1e-12, K_max, points)
    R = np.array([np.sort_complex(loop.roots(K)) for K in Ks])
    fig, ax = plt.subplots(figsize=(6.0, 6.0))
    ax.plot(R.real.ravel(), R.imag.ravel(), ".", ms=1.2, color="tab:blue", alpha=0.6)
    P = np.array(loop.poles)
    Z = np.array(loop.zeros)
    ax.plot(P.real, P.imag, "x", color="tab:red", ms=7, mew=1.6, label="open-loop poles")
    if Z.size:
        ax.plot(Z.real, Z.imag, "o", mfc="none", color="k", ms=6, label="open-loop zeros")
    if arrows:
        span = max(np.abs(P.imag).max(), 1.0)
        for d in departure_angles(loop):
            p = d["pole"]
            if abs(p.real) > 1e-9 * (1 + abs(p)):
                continue
            for a in d["angles"]:
                L = 0.06 * span
                ax.annotate("", xy=(p.real + L * math.cos(a), p.imag + L * math.sin(a)),
                            xytext=(p.real, p.imag),
                            arrowprops=dict(arrowstyle="->", color="tab:green", lw=1.6))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    if xlim:
        ax.set_xlim(*xlim)
    if ylim:
        ax.set_ylim(*ylim)
    ax.set_xlabel("Re s")
    ax.set_ylabel("Im s")
    ax.set_title(title or "root locus (arrows: departure angles)")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def bode_plot(systems: dict, w: np.ndarray | None = None, title: str = ""):
    """Magnitude (dB) and phase (deg) of python-control systems (Figs. 3.22–3.27 style)."""
    import control

    plt = _plt()
    w = np.geomspace(1e-2, 1e4, 2000) if w is None else w
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
    for name, sys in systems.items():
        resp = control.frequency_response(sys, w)
        H = np.asarray(resp.complex).ravel()
        a1.semilogx(w, 20 * np.log10(np.abs(H)), label=name)
        a2.semilogx(w, np.degrees(np.unwrap(np.angle(H))), label=name)
    a1.set_ylabel("magnitude (dB)")
    a2.set_ylabel("phase (deg)")
    a2.set_xlabel("ω (rad/s)")
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3, which="both")
    a2.grid(alpha=0.3, which="both")
    a1.set_title(title)
    fig.tight_layout()
    return fig


def step_plot(sys, T: float = 20.0, points: int = 4000, title: str = ""):
    """Step response of a python-control system (Fig. 3.28 style)."""
    import control

    plt = _plt()
    t = np.linspace(0, T, points)
    resp = control.step_response(sys, t)
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(resp.time, np.asarray(resp.outputs).ravel())
    ax.set_xlabel("t (s)")
    ax.set_ylabel("y")
    ax.set_title(title or "step response")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# minimax designs (flexsym.minimax, flexsym.hinf)
# --------------------------------------------------------------------------


def equalizer_plot(result, num, den, weights, *, omega=None):
    """``|VS|²``, ``|WT|²`` and their sum against log ω: the sum is flat at λ² (3.20) for an equalizer."""
    from .hinf import _omega_grid, cost_profile

    plt = _plt()
    omega = _omega_grid(num, den, weights, 4001) if omega is None else np.asarray(omega, float)
    zs, zt = cost_profile(num, den, weights, _controller_tf(result), omega)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.loglog(omega, zs, label=r"$|VS|^2$")
    ax.loglog(omega, zt, label=r"$|WT|^2$")
    ax.loglog(omega, zs + zt, "k", lw=2, label=r"$|VS|^2+|WT|^2$")
    ax.axhline(result.lam ** 2, color="r", ls="--", label=rf"$\lambda^2 = {result.lam ** 2:.5g}$")
    ax.set_xlabel(r"$\omega$ (rad/s)")
    ax.set_ylabel("weighted sensitivities")
    ax.set_title(f"equalizing property, max |Z/λ² − 1| = {result.max_deviation:.1e}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def step_bode_plot(controller, plant, *, t_final: float = 10.0, omega=None, title: str = ""):
    """Step response of the unity-feedback loop and Bode plot of the loop gain GH (Figs. 3.12–3.14).

    ``controller`` is a :class:`~flexsym.minimax.MinimaxResult` or a python-control
    LTI; ``plant`` a python-control LTI (e.g. the 12th-order evaluation model).
    """
    import control

    plt = _plt()
    G = _controller_tf(controller)
    L = G * plant
    T = control.feedback(L, 1)
    t = np.linspace(0.0, t_final, 2001)
    resp = control.step_response(T, t)
    omega = np.logspace(-1, 3, 3000) if omega is None else np.asarray(omega, float)
    fr = control.frequency_response(L, omega)
    mag, ph = np.abs(fr.complex).reshape(-1), np.unwrap(np.angle(fr.complex).reshape(-1))
    fig, axs = plt.subplots(3, 1, figsize=(6.4, 7.5))
    axs[0].plot(resp.time, np.asarray(resp.outputs).reshape(-1))
    axs[0].set_xlabel("t (s)"); axs[0].set_ylabel("y (step)")
    axs[1].semilogx(omega, 20 * np.log10(mag)); axs[1].set_ylabel("|GH| (dB)")
    axs[2].semilogx(omega, np.degrees(ph)); axs[2].set_ylabel("arg GH (deg)")
    axs[2].set_xlabel(r"$\omega$ (rad/s)")
    for a in axs:
        a.grid(True, which="both", alpha=0.3)
    axs[0].set_title(title or "closed-loop step response and loop gain")
    fig.tight_layout()
    return fig


def pole_map_plot(pole_sets: dict, *, title: str = ""):
    """Closed-loop pole maps (e.g. nominal vs 30 % frequency drop), symmetric-log axes."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    allp = []
    for (label, poles), m in zip(pole_sets.items(), "oxs+^v"):
        p = np.asarray(poles, complex)
        allp.append(p)
        ax.plot(p.real, p.imag, m, mfc="none", label=label)
    _symlog_imag(ax, np.concatenate(allp) if allp else np.zeros(1))
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("Re s"); ax.set_ylabel("Im s")
    ax.set_title(title or "closed-loop poles")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def mixsyn_trend_plot(rows, lam0: float):
    """``|γ(ε)/λ(0) − 1|`` and ``|λ(ε)/λ(0) − 1|`` against ε (log–log)."""
    plt = _plt()
    rows = [r for r in rows if r.eps > 0]
    e = np.array([r.eps for r in rows])
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    ax.loglog(e, [abs(r.lam / lam0 - 1) for r in rows], "o-", label=r"Kwakernaak $\lambda(\varepsilon)$")
    g = [(r.eps, abs(r.hinf.gamma / lam0 - 1)) for r in rows if r.hinf is not None]
    if g:
        ax.loglog(*zip(*g), "x--", label=r"slycot $\gamma(\varepsilon)$")
    ax.set_xlabel(r"$\varepsilon$"); ax.set_ylabel(r"relative distance to $\lambda(0)$")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# sensor placement (flexsym.placement)
# --------------------------------------------------------------------------


def landscape_plot(result, printed: Sequence[float] | None = None):
    """J*(x₁, x₂) over the search grid (two sensors), with the initial and optimal S."""
    if len(result.grid_axes) != 2:
        raise ValueError("landscape_plot needs exactly two sensors")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5.4, 4.4))
    X, Y = np.meshgrid(*result.grid_axes, indexing="ij")
    Z = np.where(np.isfinite(result.grid_J), result.grid_J, np.nan)
    cs = ax.contourf(X, Y, Z, levels=30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="J*(S)  (4.6)")
    ax.plot(*result.S0, "ws", label=f"start S⁰ = {result.S0}")
    ax.plot(*result.S_opt, "r*", ms=12, label=f"computed S* = ({result.S_opt[0]:.2f}, {result.S_opt[1]:.2f})")
    if printed is not None:
        ax.plot(*printed, "o", mfc="none", mec="orange", ms=12, mew=2, label=f"printed S* = {tuple(printed)}")
    ax.set_xlabel("x₁ (position sensor)")
    ax.set_ylabel("x₂ (rate sensor)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("J* landscape")
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# finite-element convergence (flexsym.fem)
# --------------------------------------------------------------------------


def fem_convergence_plot(result, title: str = ""):
    """Relative eigenvalue error of the FEM modes against the element size (log–log).

    One line per mode from :func:`flexsym.fem.fem_convergence`, with the median of the
    observed orders between successive meshes in the legend (robust to the coarsest
    mesh, not yet asymptotic, and to the finest, where rounding takes over) and an h⁴
    reference slope (cubic Hermite elements: λ_i(h) − λ_i = O(h⁴)).

    Parameters
    ----------
    result : flexsym.fem.FEMConvergence
        The refinement study.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from flexsym.fem import Section, fem_convergence
    >>> from flexsym.modes import kL
    >>> c = fem_convergence(Section(1.0, 1.0, 1.0), 2, elements=(4, 8, 16),
    ...                     reference=[float(kL(i, 20)) ** 4 for i in (1, 2)])
    >>> fig = fem_convergence_plot(c)
    >>> len(fig.axes[0].lines)        # two modes and the h⁴ slope
    3
    """
    from .fem import FEMConvergence

    if not isinstance(result, FEMConvergence):
        raise ValueError("result must be a flexsym.fem.FEMConvergence")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.0, 4.4))
    h = np.asarray(result.h)
    errors = np.maximum(np.asarray(result.errors), 1e-300)
    for i in range(errors.shape[1]):
        p = float(np.median(result.orders[:, i])) if result.orders.size else float("nan")
        ax.loglog(h, errors[:, i], "o-", label=f"mode {i + 1}: observed order {p:.2f} (median)")
    ref = errors[0, 0] * (h / h[0]) ** 4
    ax.loglog(h, ref, "k--", lw=1, label="h⁴")
    ax.invert_xaxis()
    ax.set_xlabel("largest element length h")
    what = "exact" if result.reference is not None else "Richardson-extrapolated"
    ax.set_ylabel(f"|λ_i(h)/λ_i − 1| ({what} λ_i)")
    ax.set_title(title or "Hermite beam elements: eigenvalue convergence")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# spillover (flexsym.spillover)
# --------------------------------------------------------------------------


def spillover_sweep_plot(eps, abscissa, certificates: dict, *, title: str = ""):
    """Spectral abscissa of the closed loop against a spillover scale, with the tests that certify it.

    Parameters
    ----------
    eps : sequence of float
        The scale ε of the measurement spillover (C_r → εC_r), positive, drawn on a log axis.
    abscissa : sequence of float
        max Re λ of (2.32) of [Thesis]_ (:func:`flexsym.spillover.spectral_abscissa`) at each ε.
    certificates : dict
        label → sequence of bool, one per ε: where a sufficient condition certifies
        stability (drawn as ticks, one row per label).
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = spillover_sweep_plot([1e-3, 1e-2, 1e-1], [-0.5, -0.2, 0.3],
    ...                            {"test A": [True, True, False]})
    >>> ax = fig.axes[0]
    >>> ax.get_legend_handles_labels()[1]
    ['spectral abscissa of (2.32)', 'test A certifies']
    >>> ax.lines[-1].get_xdata().tolist()          # the ε where test A certifies
    [0.001, 0.01]
    """
    eps = np.asarray(eps, dtype=float)
    abscissa = np.asarray(abscissa, dtype=float)
    if eps.ndim != 1 or eps.shape != abscissa.shape or not (eps > 0).all():
        raise ValueError("eps and abscissa must be 1-d of the same length, eps > 0")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.semilogx(eps, abscissa, "k-", label="spectral abscissa of (2.32)")
    ax.axhline(0, color="0.5", lw=0.7)
    for k, (label, c) in enumerate(certificates.items()):
        c = np.asarray(c, dtype=bool)
        if c.shape != eps.shape:
            raise ValueError(f"certificates[{label!r}] must have one entry per eps")
        e_ok = eps[c]
        if e_ok.size:
            ax.plot(e_ok, np.full(e_ok.size, 0.15 * (k + 1)), "|", ms=8, label=f"{label} certifies")
    ax.set_xlabel("measurement-spillover scale ε (C_r → εC_r)")
    ax.set_ylabel("max Re λ")
    ax.set_title(title or "Spillover: stability vs the sufficient conditions")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_ylim(-1.0, 2.0)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# robustness over a parameter (flexsym.robust) and studies (flexsym.study)
# --------------------------------------------------------------------------
def _intervals_rows(result):
    """(lo, hi, state) float rows of a :class:`flexsym.robust.StabilityIntervals`."""
    return [(float(iv.lo.mid()), float(iv.hi.mid()), iv.stable) for iv in result.intervals]


_STATE_COLOUR = {True: "tab:green", False: "tab:red", None: "0.6"}


def stability_intervals_plot(results: dict, *, marks: dict | None = None, title: str = "",
                             xlabel: str = "frequency scale f (ω_i → f ω_i)", log: bool = True):
    """Certified stable (green) and unstable (red) intervals of several loops on one axis.

    Parameters
    ----------
    results : dict
        ``{label: flexsym.robust.StabilityIntervals}``, one row each (top to bottom).
    marks : dict or None
        ``{label: p}``: a tested parameter value drawn on that row (e.g. the text's 30 % drop).
    title, xlabel : str
        Labels.
    log : bool
        Logarithmic parameter axis.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from flexsym.robust import polynomial_family, stability_intervals
    >>> res = stability_intervals(polynomial_family([1, 3, 3, [1, 1]], "k"), 0.5, 20)
    >>> fig = stability_intervals_plot({"(s + 1)³ + k": res}, marks={"(s + 1)³ + k": 4.0})
    >>> [round(float(p.get_width()), 6) for p in fig.axes[0].patches]  # stable (0.5, 8), unstable
    [7.5, 12.0]
    """
    plt = _plt()
    labels = list(results)
    fig, ax = plt.subplots(figsize=(7.0, 0.55 * len(labels) + 1.3))
    for row, label in enumerate(labels):
        y = len(labels) - 1 - row
        for lo, hi, state in _intervals_rows(results[label]):
            ax.barh(y, hi - lo, left=lo, height=0.6, color=_STATE_COLOUR[state],
                    edgecolor="k", lw=0.4)
        if marks and label in marks:
            ax.plot([marks[label]], [y], "kv", ms=7)
    ax.set_yticks(range(len(labels)), labels[::-1], fontsize=8)
    if log:
        ax.set_xscale("log")
    ax.axvline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel(xlabel)
    ax.set_title(title or "certified stability intervals (green stable, red unstable, ▼ tested)",
                 fontsize=9)
    fig.tight_layout()
    return fig


def frequency_loci_plot(fs, roots, result=None, *, marks: Sequence[float] = (), title: str = "",
                        xlabel: str = "frequency scale f (ω_i → f ω_i)"):
    """Closed-loop root loci over a parameter, coloured by it, above its certified intervals.

    Parameters
    ----------
    fs : array_like
        Parameter values, shape (N,) (positive: the colour scale is logarithmic).
    roots : array_like
        Closed-loop roots at each value, shape (N, n) (complex).
    result : flexsym.robust.StabilityIntervals or None
        Drawn as a bar under the loci (green stable, red unstable).
    marks : sequence of float
        Parameter values whose roots are drawn as black crosses (e.g. the tested point).
    title, xlabel : str
        Labels.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    The roots of s² + (f − 1)s + 1 cross the imaginary axis at f = 1:

    >>> fs = np.geomspace(0.1, 10, 50)
    >>> roots = np.array([np.roots([1, f - 1, 1]) for f in fs])
    >>> fig = frequency_loci_plot(fs, roots, marks=[1.0])
    >>> len(fig.axes[0].collections) >= 1
    True
    """
    import matplotlib.colors as mcolors

    fs = np.asarray(fs, dtype=float)
    roots = np.asarray(roots, dtype=complex)
    if fs.ndim != 1 or roots.ndim != 2 or roots.shape[0] != fs.shape[0] or not (fs > 0).all():
        raise ValueError("fs must be (N,) positive and roots (N, n)")
    plt = _plt()
    if result is None:
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        bar = None
    else:
        fig, (ax, bar) = plt.subplots(2, 1, figsize=(6.4, 5.6),
                                      gridspec_kw={"height_ratios": [5, 1]})
    norm = mcolors.LogNorm(vmin=fs.min(), vmax=fs.max())
    cs = np.repeat(fs, roots.shape[1])
    sc = ax.scatter(roots.real.ravel(), roots.imag.ravel(), c=cs, norm=norm, s=4, cmap="viridis")
    for f in marks:
        k = int(np.argmin(np.abs(np.log(fs / f))))
        ax.plot(roots[k].real, roots[k].imag, "kx", ms=6, label=f"f = {fs[k]:.3g}")
    _symlog_imag(ax, roots.ravel())
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("Re s")
    ax.set_ylabel("Im s")
    if marks:
        ax.legend(fontsize=8)
    fig.colorbar(sc, ax=ax, label="f")
    ax.set_title(title or "closed-loop roots over the frequency scale", fontsize=9)
    if bar is not None:
        for lo, hi, state in _intervals_rows(result):
            bar.barh(0, hi - lo, left=lo, color=_STATE_COLOUR[state], edgecolor="k", lw=0.4)
        for f in marks:
            bar.plot([f], [0], "kv", ms=7)
        bar.set_xscale("log")
        bar.set_yticks([])
        bar.set_xlabel(xlabel + ": certified stable (green) / unstable (red)", fontsize=8)
    fig.tight_layout()
    return fig


def study_histogram_plot(values, stable=None, *, bins: int = 60, xlabel: str = "", title: str = ""):
    """Histogram of a Monte Carlo study's per-sample value, stable and unstable samples stacked.

    Parameters
    ----------
    values : array_like
        One value per sample (e.g. the spectral abscissa max Re s of each closed loop).
    stable : array_like of bool or None
        Per sample: certified stable (stacked in green) or not (red).
    bins : int
        Number of bins.
    xlabel, title : str
        Labels.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> v = np.linspace(-1, 1, 101)
    >>> fig = study_histogram_plot(v, v < 0, bins=10)
    >>> float(sum(p.get_height() for p in fig.axes[0].patches))
    101.0
    """
    values = np.asarray(values, dtype=float)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    edges = np.histogram_bin_edges(values[np.isfinite(values)], bins=bins)
    if stable is None:
        ax.hist(values, bins=edges, color="0.5")
    else:
        stable = np.asarray(stable, dtype=bool)
        ax.hist([values[stable], values[~stable]], bins=edges, stacked=True,
                color=["tab:green", "tab:red"], label=["stable", "unstable"])
        ax.legend(fontsize=8)
    ax.set_xlabel(xlabel or "value")
    ax.set_ylabel("samples")
    ax.set_title(title or "Monte Carlo study", fontsize=9)
    fig.tight_layout()
    return fig


def study_map_plot(x, y, state, *, xlabel: str = "", ylabel: str = "", title: str = "",
                   logy: bool = False):
    """A stability map of a grid study: cells stable (green), unstable (red), undecided (grey).

    Parameters
    ----------
    x, y : array_like
        Grid values of the two parameters, shapes (nx,) and (ny,).
    state : array_like
        Shape (nx, ny): 1 stable, 0 unstable, −1 undecided.
    xlabel, ylabel, title : str
        Labels.
    logy : bool
        Logarithmic second axis (e.g. a frequency scale).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> x, y = np.linspace(0, 3, 4), np.linspace(0.5, 2, 3)
    >>> fig = study_map_plot(x, y, np.ones((4, 3), int))
    >>> fig.axes[0].collections[0].get_array().shape     # (ny, nx) cells
    (3, 4)
    """
    import matplotlib.colors as mcolors

    x, y = np.asarray(x, float), np.asarray(y, float)
    state = np.asarray(state)
    if state.shape != (x.size, y.size):
        raise ValueError(f"state must have shape ({x.size}, {y.size}), got {state.shape}")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.0, 4.4))
    cmap = mcolors.ListedColormap(["0.6", "tab:red", "tab:green"])
    ax.pcolormesh(*_cell_edges(x, y, logy), state.T, cmap=cmap, vmin=-1.5, vmax=1.5,
                  shading="flat")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel or "first parameter")
    ax.set_ylabel(ylabel or "second parameter")
    ax.set_title(title or "stability map (green stable, red unstable, grey undecided)", fontsize=9)
    fig.tight_layout()
    return fig


def _cell_edges(x, y, logy):
    def edges(v, log):
        if v.size == 1:
            return np.array([v[0] * 0.9, v[0] * 1.1]) if log else np.array([v[0] - 0.5, v[0] + 0.5])
        w = np.log(v) if log else v
        mid = (w[1:] + w[:-1]) / 2
        e = np.r_[w[0] - (mid[0] - w[0]), mid, w[-1] + (w[-1] - mid[-1])]
        return np.exp(e) if log else e
    return edges(x, False), edges(y, logy)
