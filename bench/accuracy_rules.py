"""The accuracy benchmark's rules, shared by bench/accuracy_cost.py (which measures) and
bench/accuracy_report.py (which writes the tables): the kinds of reference and the tolerance."""

# What each kind of reference is; the page's summary table names them.
REFERENCE_KINDS = {
    "closed form": "a closed-form solution",
    "published transforms": "the published transforms, in double",
    "monte carlo": "the model's integrals by Monte Carlo in double, with their own error stated (a ground truth)",
    "direct measurement": "measured directly, no reference image",
    "convergence": "the same renderer at its most accurate setting (convergence only)",
    "supersampled": "the same renderer at its most accurate setting, at 4x the resolution and box-filtered "
                    "(convergence only)",
}
# A more accurate setting may be worse than a less accurate one by at most this much: 5% of the
# error plus 0.05 CIEDE2000 (a twentieth of a just-noticeable difference; the error of an 8-bit image
# against an unquantized reference cannot go below about 0.1-0.3 in flat regions, so smaller steps
# are the rounding of the output). A regression threshold, not a bound.
TOLERANCE_REL, TOLERANCE_ABS = 0.05, 0.05
