"""flexsym: rebuild, check and extend a dissertation on robust control of flexible structures.

The public API of every method module is importable from the package itself
(``from flexsym import zeros, BeamModel``), lazily: a name's module is imported
on first use, so ``import flexsym`` costs nothing and the command line starts
fast.  :data:`EXPORTS` lists, per module, the names it exports (its
``__all__``, less a name that is also a submodule's, such as the function
``flexsym.zeros.zeros``, since importing the submodule rebinds the name;
``tests/test_api.py`` keeps the two in step).  The layers above the
methods are sub-packages: :mod:`flexsym.thesis` (the dissertation's text and
printed data), :mod:`flexsym.claims`, :mod:`flexsym.report`, :mod:`flexsym.cli`.
See README.md for a tour.
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

EXPORTS: dict[str, tuple[str, ...]] = {
    "errors": (
        "FlexsymError", "CertificationError", "AssumptionError", "ConvergenceError", "HinfError",
    ),
    "polynomials": (
        "as_poly", "adjoint", "polymul", "polyadd", "is_para_hermitian", "AxisSplit",
        "split_by_axis", "spectral_factor", "sylvester", "sylvester_exact", "solve_diophantine",
        "SylvesterReport", "sylvester_report", "cancel_common_roots", "AXIS_TOL",
    ),
    "hamilton": (
        "BeamSymbols", "PartsResult", "BeamDerivation", "beam_symbols", "first_variation",
        "integrate_by_parts", "move_derivatives_off", "variation_coefficients",
        "derive_beam_equations", "is_identically_zero", "sign_factor",
    ),
    "modes": (
        "ModeDerivation", "derive_modes", "zero_on_roots", "stable_mode_shape_expression",
        "derive_kL_asymptotic", "kL", "kL_arb", "kL_float", "kL_offset", "kL_asymptotic", "sigma",
        "Phi", "mode_shape", "mode_shapes", "mode_shape_textbook", "mode_shape_mp",
        "mode_shape_arb", "mode_shape_ball", "sigma_arb", "Phi_arb", "ModeConstants",
        "mode_constants",
    ),
    "model": (
        "Beam", "BeamModel", "derive_model_matrices", "FT", "secular_basis", "secular_poly",
        "modal_balls", "sensor_gains", "numerator_poly", "denominator_poly",
    ),
    "numerator": (
        "NumeratorSymbols", "TransferFunctionDerivation", "IDENTITIES", "numerator_symbols",
        "derive_transfer_function", "cross_check_solve", "zero_difference",
        "prove_numerator_identities", "derive_gain_asymptotic",
    ),
    "exact": (
        "ExactDerivation", "derive_exact_transfer_function", "closed_form_numerator",
        "closed_form_denominator", "ExactTransferFunction", "exact_transfer_function",
        "exact_poles", "ExactZeros", "exact_zero_report", "exact_zeros", "exact_first_nmp_zero",
        "nmp_zero_asymptotic",
    ),
    "zeros": (
        "Zero", "ZeroSet", "approximate_roots", "certify_roots", "secular_zeros",
        "certified_zero_set", "poles", "zeros_sweep", "gain_sum", "float_up",
    ),
    "loci": (
        "Event", "Loci", "track_loci", "sum_one_positions", "collisions", "pole_crossings",
        "nmp_onset", "interlacing_range", "ConvergenceTable", "convergence_table",
    ),
    "rootlocus": (
        "departure_angle_function", "OpenLoop", "departure_angles", "numerical_departure_angle",
        "PoleStability", "k_stability", "crossing_gains", "rigid_body_slope",
    ),
    "leadlag": (
        "DepartureDerivation", "derive_departure_angles", "PlantClass", "classify_plant",
        "classify_beam", "structure_model", "class_plant", "plant_from_structure",
        "GeneralizedLeadLag", "theorem33_conditions", "closed_loop_poles", "min_damping",
        "choose_gain", "DesignResult", "design_leadlag", "frequency_drop_margin",
    ),
    "minimax": (
        "Weights", "stable_params_from_poly", "check_assumptions", "flexible_weights",
        "double_integrator_weights", "lambda0", "MinimaxResult", "equalizer_certificate",
        "equalizer_cost", "DirectStructure", "direct_structure", "minimax_parametrized",
        "minimax_direct", "minimax_design", "minimax_track", "stable_poly", "MixedStructure",
        "mixed_sensitivity_structure", "MixedBounds", "mixed_sensitivity_bounds",
        "mixed_sensitivity",
    ),
    "hinf": (
        "HAVE_SLYCOT", "shift_axis", "shifted_problem", "HinfResult", "mixsyn_design",
        "mixsyn_closed_loop", "MixsynLimit", "mixsyn_limit", "equalizer_shift_track", "ShiftRow",
        "mixsyn_sweep", "cost_profile",
    ),
    "spillover": (
        "Partition", "beam_modal_plant", "partition", "derive_augmented_system",
        "augmented_matrix", "closed_loop_matrix", "observer_controller", "LyapunovTest",
        "lyapunov_test", "Theorem22", "theorem_2_2_bound", "SmallGainTest", "small_gain_test",
        "frequency_grid", "spillover_thresholds", "spectral_abscissa",
    ),
    "placement": (
        "eigenvalue_condition_numbers", "kappa2", "robustness_index", "eigenvector_subspaces",
        "optimal_eigenvectors", "optimal_index", "initial_eigenvectors", "orthonormal_targets",
        "gain_from_eigenstructure", "assign_observer", "place_poles_observer",
        "state_feedback_gain", "EigenstructureDesign", "PlacementResult",
        "optimal_sensor_placement", "beam_placement_problem", "derive_theorem_4_2",
        "PLACEMENT_KINDS", "PlacementProblem", "placement_problem", "index_gradient",
        "CertifiedPlacement", "certified_placement", "ClosedLoopStability",
        "closed_loop_stability",
    ),
    "plots": (
        "pole_zero_plot", "loci_plot", "gain_sum_plot", "mode_shapes_plot", "convergence_plot",
        "root_locus_plot", "bode_plot", "step_plot", "equalizer_plot", "step_bode_plot",
        "pole_map_plot", "mixsyn_trend_plot", "landscape_plot", "fem_convergence_plot",
        "spillover_sweep_plot", "stability_intervals_plot", "frequency_loci_plot",
        "study_histogram_plot", "study_map_plot",
    ),
    "structure": (
        "Segment", "End", "Structure", "END_KINDS", "PRESETS", "preset", "load_structure",
    ),
    "robust": (
        "DROP", "ZERO", "PAIR", "CharacteristicFamily", "polynomial_family", "loop_family",
        "callable_family", "matrix_family", "observer_family", "routh_count", "StabilityInterval",
        "StabilityBoundary", "StabilityIntervals", "stability_intervals", "MapBox",
        "StabilityMap", "stability_map", "Bound", "Margins", "margins",
    ),
    "modal": (
        "ACTUATOR_KINDS", "SENSOR_KINDS", "MODAL_FORMAT", "Actuator", "Sensor", "ModalModel",
        "ModalZeroSet", "modal_numerator", "modal_zeros", "load_modal",
    ),
    "fem": (
        "Section", "fem_modal", "fem_frequencies", "fem_convergence", "FEMConvergence",
    ),
    "eigenmodes": (
        "ConfigurationSymbols", "ModalRow", "ConfigurationDerivation", "derive_configuration",
        "CharacteristicEquation", "characteristic_equation", "modes_below", "ModeShape",
        "NaturalModes", "natural_modes",
    ),
    "study": (
        "STUDY_KINDS", "PLANT_KINDS", "StudySpec", "load_spec", "StudyResult", "run_study",
        "wilson_interval",
    ),
    "family": (
        "PlantFamily", "CrossingPole", "BeamFamily", "ModalFamily", "as_family",
        "structure_family", "fem_family",
    ),
    "exact_structure": (
        "ExactStructureDerivation", "derive_structure_transfer_function",
        "StructureTransferFunction", "structure_transfer_function", "ExactStructureZero",
        "exact_structure_zeros", "exact_structure_poles", "ZeroConvergence", "zero_convergence",
    ),
}
"""Public names of each method module (``flexsym.<module>``), exported by the package."""

_WHERE = {name: mod for mod, names in EXPORTS.items() for name in names}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    mod = _WHERE.get(name)
    if mod is None:
        raise AttributeError(f"module 'flexsym' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"flexsym.{mod}"), name)
    globals()[name] = value  # cache: later lookups bypass __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
