"""The one table of allowed errors of the Python tests against tests/reference/.

The values are the Rust crates' own contracts and measured allowances (the module computes
them through the same code path): see crates/fracosc-special/tests/it/allowance.rs and
tests/it/tolerance.rs.
"""

EPS = 2.0 ** -52

# Mittag-Leffler f64: |E - Et| <= ML_KAPPA_EPS * kappa * eps * |Et|, kappa = max(1, |z E'/E|)
ML_KAPPA_EPS = 100.0
# Mittag-Leffler digits=30 against the 25-digit references: relative
ML_MP_REL = 1e-24
# Mittag-Leffler family (derivatives, Prabhakar), f64 against 40 digits, as for E
ML_FAMILY_KAPPA_EPS = 100.0
# G, G', G'' f64 against green.json: |v - ref| / max|ref| for t <= 2, relative beyond
GREEN_OSC_ABS_OVER_MAX = 1e-15
GREEN_TAIL_REL = 1e-14
# responses against response.json, relative to max|y| (max|y'|) on the grid
RESPONSE = {"closed-form": 1e-14, "quadrature": 1e-13}
# Coiflet filters (40-digit reference) and tables (25 digits), f64
COIFLET_FILTER_ABS = 4e-16
COIFLET_TABLE_ABS = 1e-14  # as the crate's TABLE_F64 (measured worst 1.1e-15)
# Coiflet filters at digits=30 against 40 digits
COIFLET_FILTER_MP_ABS = 1e-29
