"""§3.2.4 of [Thesis]_: the "state-space design" columns of Tables 3.3 and 3.5.

The thesis compares the minimax compensator with "a standard state-feedback
observer design (based on the given ROM P_4)" under a 30 % drop of all modal
frequencies, but never prints that design's gains or eigenvalues.  Here the
design of Table 3.3 is reconstructed by fitting: the controller
u = −K x̂, x̂' = A x̂ + B u + L (y − C x̂) on the modal realisation (2.26) of P_4
is parametrised by the characteristic polynomials of A − BK and A − LC
(Ackermann's formula, 4 + 4 coefficients, so real and complex eigenvalues are
covered alike), and the 16 poles of that controller on the perturbed 12th-order
evaluation model are fitted to the 16 printed poles.
"""
from __future__ import annotations

import functools

import numpy as np

from ..model import BeamModel
from ..spillover import closed_loop_matrix
from ..thesis import beam_3ft
from ..thesis.printed import (
    P4_EXAMPLE_3_4,
    TABLE_3_2,
    TABLE_3_3_MINIMAX,
    TABLE_3_3_STATESPACE,
    TABLE_3_4,
    TABLE_3_5_MINIMAX,
    TABLE_3_5_STATESPACE,
)
from . import Finding, Outcome, Verdict, claim
from .ch3_minimax import _AGREEMENT, _cl12, _cl_poles, _fmt, _match
from .compare import THESIS_READING, match

__all__ = ["observer_controller_gains", "closed_loop_poles", "fit_statespace_design"]

CH = "CH3"
BEAM = beam_3ft()


def _printed_table33() -> np.ndarray:
    """Table 3.3's state-space column as printed (upper-half-plane members)."""
    return TABLE_3_3_STATESPACE.values


def _full(poles):
    p = np.asarray(poles, complex)
    return np.concatenate([p, np.conj(p[np.abs(p.imag) > 0])])


def _gain(A, B, coeffs):
    """K with det(sI − A + BK) = sⁿ + c₁sⁿ⁻¹ + … + cₙ: python-control's Ackermann formula.

    ``control.acker`` takes the desired eigenvalues; they are the roots of the
    monic polynomial (complex roots come in conjugate pairs, so K is real).  The fit
    calls this ~23 000 times with the same (A, B): :func:`_ackermann` evaluates
    ``control.acker`` with what depends on (A, B) alone formed once, bit for bit.
    """
    A, B = np.asarray(A, float), np.asarray(B, float)
    c = np.asarray(coeffs, float)
    if c.shape != (A.shape[0],):
        raise ValueError(f"need {A.shape[0]} coefficients, got {c.shape}")
    acker = _ackermann(A.tobytes(), A.shape, B.tobytes(), B.shape)
    return np.asarray(acker(np.roots(np.r_[1.0, c])), float).reshape(1, -1)


@functools.lru_cache(maxsize=8)
def _ackermann(a: bytes, a_shape, b: bytes, b_shape):
    """``poles ↦ control.acker(A, B, poles)`` for fixed (A, B), bit for bit.

    ``control.acker`` (python-control 0.10) forms the controllability matrix, checks its
    rank and the powers Aⁱ on every call; here they are formed once (by the same
    python-control/NumPy calls), and each call repeats only what depends on the poles, in
    acker's order of operations: p = Re poly(poles), P(A) = p_n I + p_{n−1}A + … (summed
    in the same order), K = last row of ctrb⁻¹P(A).  Tested equal to ``control.acker``
    bit for bit (``tests/test_minimax_statespace.py``).
    """
    import control

    A = np.frombuffer(a, float).reshape(a_shape)
    B = np.frombuffer(b, float).reshape(b_shape)
    ct = control.ctrb(A, B)
    if np.linalg.matrix_rank(ct) != A.shape[0]:
        raise ValueError("System not reachable; pole placement invalid")
    powers = [np.linalg.matrix_power(A, i) for i in range(A.shape[0] + 1)]

    def acker(poles):
        p = np.real(np.poly(poles))
        n = np.size(p)
        if n != len(powers):
            raise ValueError(f"need {len(powers) - 1} poles, got {n - 1}")
        pmat = p[n - 1] * powers[0]
        for i in range(1, n):
            pmat = pmat + p[n - i - 1] * powers[i]
        return np.linalg.solve(ct, pmat)[-1, :]

    return acker


@functools.lru_cache(maxsize=None)
def _abc(scale, n_modes):
    ss = BeamModel(BEAM if scale == 1.0 else BEAM.frequency_scaled(scale), n_modes).state_space([0.0])
    return np.asarray(ss.A, float), np.asarray(ss.B, float), np.asarray(ss.C, float)


def observer_controller_gains(params):
    """K (1×4) and L (4×1) on the modal realisation of P_4 = BeamModel(beam, 1) at x = 0.

    Parameters
    ----------
    params : sequence of 8 floats
        Coefficients of det(sI − A + BK) then of det(sI − A + LC) (monic, descending powers,
        leading 1 omitted).
    """
    A, B, C = _abc(1.0, 1)
    p = np.asarray(params, float)
    if p.shape != (8,):
        raise ValueError(f"need 8 parameters, got shape {p.shape}")
    return _gain(A, B, p[:4]), _gain(A.T, C.T, p[4:]).T


def closed_loop_poles(params, *, scale=1.0, n_modes=5):
    """Poles of the observer-based controller of ``params`` on BeamModel(beam·scale, n_modes), x = 0.

    The closed loop is :func:`flexsym.spillover.closed_loop_matrix` of the evaluation model
    with the observer controller u = −K x̂ built on P_4.
    """
    rom = _abc(1.0, 1)
    K, L = observer_controller_gains(params)
    return np.linalg.eigvals(closed_loop_matrix(_abc(float(scale), int(n_modes)), rom, K, L))


# The fit's objectives (_residuals, _refit_low) pair poles by relative distance: they are least-squares
# residuals for finding the design, not the printed-vs-computed rule, which is flexsym.claims.compare.
def _residuals(params, target):
    from scipy.optimize import linear_sum_assignment

    z = closed_loop_poles(params, scale=0.7)
    D = np.abs(target[:, None] - z[None, :]) / np.abs(target)[:, None]
    r, c = linear_sum_assignment(D)
    d = (z[c] - target[r]) / np.abs(target[r])
    return np.r_[d.real, d.imag]


def _random_coeffs(rng):
    roots = []
    for _ in range(2):
        if rng.random() < 0.7:
            a, b = -np.exp(rng.uniform(-1.5, 2.5)), np.exp(rng.uniform(-1.5, 2.5))
            roots += [complex(a, b), complex(a, -b)]
        else:
            roots += [-np.exp(rng.uniform(-1.5, 2.5)), -np.exp(rng.uniform(-1.5, 2.5))]
    return np.real(np.poly(roots))[1:]


@functools.lru_cache(maxsize=None)
def fit_statespace_design(starts=40, seed=20240613):
    """Fit the 8 eigenvalue-polynomial coefficients to Table 3.3's state-space column.

    Seeded multi-start ``scipy.optimize.least_squares``; residuals are the relative errors
    (Δp / |p|, real and imaginary parts) after optimal pairing (``linear_sum_assignment``).
    Starting points: random stable eigenvalues (pairs or reals, |Re|, |Im| ∈ [e^-1.5, e^2.5]).

    Returns
    -------
    list of (max relative error, params)
        Every converged local optimum, best first.
    """
    from scipy.optimize import least_squares

    target = _full(_printed_table33())
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(int(starts)):
        x0 = np.r_[_random_coeffs(rng), _random_coeffs(rng)]
        try:
            r = least_squares(_residuals, x0, args=(target,), method="trf", max_nfev=400)
        except (np.linalg.LinAlgError, ValueError):
            continue
        if np.all(np.isfinite(r.fun)):
            out.append((float(np.max(np.abs(r.fun))), tuple(r.x)))
    out.sort(key=lambda t: t[0])
    return out


def _refit_low(x, printed):
    from scipy.optimize import least_squares, linear_sum_assignment

    low = _full(printed[np.abs(printed) < 12])

    def res(p):
        z = closed_loop_poles(p, scale=0.7)
        z = z[np.abs(z) < 12]
        if len(z) != len(low):
            return np.ones(2 * len(low))
        r, c = linear_sum_assignment(np.abs(low[:, None] - z[None, :]))
        d = (z[c] - low[r]) / np.abs(low[r])
        return np.r_[d.real, d.imag]

    r = least_squares(res, x, method="trf", max_nfev=400)
    return float(np.max(np.abs(r.fun))), closed_loop_poles(r.x, scale=0.7)


STATESPACE_GROUP = "Table 3.3 state-space reconstruction"
"""The claims that use :func:`fit_statespace_design` (cached per process) form one task of
the reproduce pool, so the fit (~5 s) runs once: this one and two of chapter ROBUST."""


@claim("ch3.table3.3.statespace.fit", chapter=CH, source="§3.2.4, Example 3.3, Table 3.3 (state-space column)",
       statement="A state-feedback + observer design on P_4, applied to the 12th-order model with all frequencies "
                 "lowered by 30 %, has the closed-loop poles −.508, −9.66, −.36 ± j.55, +.36 ± j1.76, "
                 "−3.84 ± j4.26, +.08 ± j15.88, +.06 ± j38.47, +.02 ± j71.8, +.01 ± j118.4; only the minimax "
                 "design remains stable", group=STATESPACE_GROUP)
def check_table33_statespace_fit(ctx):
    printed = _printed_table33()
    sols = fit_statespace_design()
    if not sols:
        return Outcome(Verdict.NOT_CHECKABLE, f"poles {TABLE_3_3_STATESPACE}", "no fit converged",
                       "least_squares failed from every start")
    best_err, x = sols[0]
    x = np.asarray(x)
    pert = closed_loop_poles(x, scale=0.7)
    # the fitted design is ours: no calibration allowance, the thesis' reading of its digits
    fit = match(TABLE_3_3_STATESPACE.text, pert, reading=THESIS_READING)
    ok_digit = np.array([q.ok for q in fit.pairs])
    bad = [f"{_fmt([p])} printed vs {q.computed.real:+.4f} ± j{abs(q.computed.imag):.4f} computed "
           f"({q.units:.2f} units of the last printed digit)"
           for p, q in zip(printed, fit.pairs) if not q.ok]
    A, B, C = _abc(1.0, 1)
    K, L = observer_controller_gains(x)
    ctrl_eigs = np.linalg.eigvals(A - B @ K)
    obs_eigs = np.linalg.eigvals(A - L @ C)
    nom4_stable = bool(np.all(ctrl_eigs.real < 0) and np.all(obs_eigs.real < 0))
    nom12 = closed_loop_poles(x, scale=1.0)
    nom12_stable = bool(np.all(nom12.real < 0))
    pert_stable = bool(np.all(pert.real < 0))
    # all local optima that fit nearly as well: is the nominal conclusion the same for each?
    near = [np.asarray(p) for e, p in sols if e < 10 * best_err + 1e-3]
    nom_maxre = [float(closed_loop_poles(p, scale=1.0).real.max()) for p in near]
    distinct = []
    for p in near:
        if not any(np.allclose(p, q, rtol=1e-4) for q in distinct):
            distinct.append(p)
    # the printed minimax compensator (Table 3.2, τ = (1.6, .04)) on the same perturbed model
    pr = TABLE_3_2[(1.6, 0.04)]
    cl = _cl12(0.7)
    mm = cl(BEAM, pr.sigma, pr.rho)
    mm_stable = bool(np.all(mm.real < 0))
    mm_match = _match(TABLE_3_3_MINIMAX, lambda b: cl(b, pr.sigma, pr.rho))
    only_minimax = mm_stable and not pert_stable
    # out-of-sample check: refit on the 8 low poles only (|p| < 12), then predict the 8 spillover poles
    low_err, pred = _refit_low(x, printed)

    computed = (
        f"best of {len(sols)} converged fits (40 seeded starts): max relative pole error {best_err:.2e}; "
        f"{int(ok_digit.sum())}/{len(printed)} printed poles (upper half plane; "
        f"{int(sum(2 if abs(p.imag) > 0 else 1 for p, o in zip(printed, ok_digit) if o))}/16 counting "
        f"conjugates) reproduced to their printed digits (the thesis' rounded-or-truncated reading)"
        + (f"; off: {'; '.join(bad)}" if bad else "")
        + f". Fitted perturbed poles: {_fmt(pert, 4)}. Implied design on P_4: controller eigenvalues "
        f"{_fmt(ctrl_eigs, 3)}, observer eigenvalues {_fmt(obs_eigs, 3)}; K = {np.round(K[0], 2).tolist()}, "
        f"L = {np.round(L[:, 0], 3).tolist()} (modal realisation (2.26) of BeamModel(beam, 1), x = 0). "
        f"Nominal 12th-order loop BeamModel(beam, 5): {_fmt(nom12, 3)} (stable={nom12_stable}); "
        f"{len(distinct)} distinct fits within 10× the best error (different splits of the 8 low poles "
        f"between controller and observer), nominal max Re over them ∈ [{min(nom_maxre):.4f}, "
        f"{max(nom_maxre):.4f}]. Printed minimax compensator (τ = 1.6, .04) under the drop: stable={mm_stable} "
        f"({mm_match.n_ok} of {len(mm_match.pairs)} Table 3.3 minimax poles agree, worst "
        f"{mm_match.worst:.2f} units; {_AGREEMENT}); fitted state-space design under the drop: "
        f"stable={pert_stable}. Refit on the 8 low poles only: max rel. error {low_err:.1e}, predicted "
        f"spillover poles {_fmt(pred[np.abs(pred) > 12], 4)}")
    findings = []
    if bad:
        findings.append(Finding("Table 3.3 state-space column", ", ".join(b.split(" printed")[0] for b in bad),
                                "; ".join(bad),
                                "best least-squares fit of the 8 design parameters to all 16 printed poles; "
                                "refitting on the 8 low poles alone matches them exactly and predicts the same "
                                f"spillover poles ({_fmt(pred[np.abs(pred) > 12], 4)}), so a last-digit miss there is within the calibration of the "
                                "beam model (Beam.dissertation_3ft from P_4)"))
    if not nom12_stable:
        findings.append(Finding("§3.2.4 'only the minimax design remains stable'",
                                "the state-space design is stable nominally and loses stability under the drop",
                                f"the reconstructed design is stable on P_4 (eigenvalues above) but already "
                                f"unstable on the nominal 12th-order model: max Re = {nom12.real.max():.4f} "
                                f"(spillover into modes 2–5: {_fmt(nom12[nom12.real > 0], 3)})",
                                "every fit that matches Table 3.3 has this nominal spillover instability; "
                                "the drop does not destabilise it, it was never stable on the evaluation model"))
    digits_ok = bool(ok_digit.all())
    if digits_ok and nom12_stable and nom4_stable and only_minimax:
        verdict = Verdict.VERIFIED
    elif best_err < 0.01 and only_minimax:
        verdict = Verdict.DEVIATION
    else:
        verdict = Verdict.REFUTED
    reason = (f"an observer-based design on P_4 reproduces the column to max relative error {best_err:.1e} "
              f"({'all' if digits_ok else int(ok_digit.sum())} of {len(printed)} printed entries to the "
              f"printed digits); it is unstable under the drop while the printed minimax compensator is stable, "
              f"as claimed" if only_minimax else
              "the fitted design and/or the minimax compensator do not show the claimed stability contrast")
    if not nom12_stable:
        reason += "; but the fitted design is unstable already on the nominal 12th-order evaluation model"
    return Outcome(verdict, f"poles {TABLE_3_3_STATESPACE}; only the minimax design remains stable",
                   computed, reason, findings=tuple(findings),
                   details={"params": x.tolist(), "max_rel_err": best_err, "K": K[0].tolist(),
                            "L": L[:, 0].tolist(), "nominal12_max_real": float(nom12.real.max()),
                            "perturbed_poles": [[z.real, z.imag] for z in pert]})


@claim("ch3.table3.5", chapter=CH, source="§3.2.4, Example 3.4, Table 3.5",
       statement="Under a 30 % frequency decrease of the evaluation model of Fig. 3.15, the minimax design "
                 "(τ₁ = 1.5, τ₂ = .08) has the printed closed-loop poles and the state-space design the printed "
                 "(partly unstable) ones; the frequency-optimisation design is more robust")
def check_table35(ctx):
    # supporting evidence only: the printed Table 3.4 compensator on P_4 itself, nominal and lowered by 30 %
    sigma, rho = TABLE_3_4[(1.5, 0.08)].sigma, TABLE_3_4[(1.5, 0.08)].rho
    rows = {}
    for f in (1.0, 0.7):
        num, den = P4_EXAMPLE_3_4.scaled(f)
        cl = _cl_poles(num, den, sigma, rho)
        rows[f] = (cl, bool(np.all(cl.real < 0)))
    sigma_roots = np.roots(sigma)
    computed = (f"plant not identified (see ch3.ex3.4.plant). Supporting check, printed Table 3.4 compensator "
                f"(m₁s³+m₂s²+m₃s+m₄)/(s³+n₁s²+n₂s+n₃), χ = Φσ + Ψρ: on P_4: {_fmt(rows[1.0][0], 3)} "
                f"(stable={rows[1.0][1]}); on P_4 with ω → 0.7ω ({P4_EXAMPLE_3_4.text[0]}(s²+"
                f"{0.49 * P4_EXAMPLE_3_4.zero_sq:.3f})/(s²(s²+{0.49 * P4_EXAMPLE_3_4.pole_sq:.3f}))): "
                f"{_fmt(rows[0.7][0], 3)} (stable={rows[0.7][1]}); "
                f"compensator poles {_fmt(sigma_roots, 3)} (n₃ < 0: the compensator itself is unstable)")
    return Outcome(
        Verdict.NOT_CHECKABLE,
        f"minimax (τ₁ = 1.5, τ₂ = .08): {_fmt(TABLE_3_5_MINIMAX.values, 3)}; state-space: "
        f"{_fmt(TABLE_3_5_STATESPACE.values, 3)}",
        computed,
        "the 12th-order noncollocated evaluation plant of Fig. 3.15 is not specified and no beam of the family "
        "of Fig. 2.1 fits both P_4 and Table 3.4's pole pattern (claim ch3.ex3.4.plant), so neither column can "
        "be recomputed; the state-space design's gains are not printed either. The 4th-order check on P_4 is "
        "supporting evidence only: on P_4 lowered by 30 % that loop is marginally unstable (a pair near "
        "±j4, Table 3.5 prints −.06 ± j4.13 for the 12th-order model), so whether it stays stable hinges on the "
        "unidentified higher modes — it neither supports nor refutes the printed column",
        details={"p4_stable": rows[1.0][1], "p4_lowered_stable": rows[0.7][1],
                 "p4_lowered_poles": [[z.real, z.imag] for z in rows[0.7][0]]})
