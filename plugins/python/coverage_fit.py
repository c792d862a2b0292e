"""coverage_fit: a post-processing component written in Python (docs/writing-plugins.md,
"Components in Python"). It fits the first-order coating law

    theta(t) = theta_inf * (1 - exp(-t / tau))

to a coverage curve: the form of a coverage that fills at a rate proportional to the free
surface, d theta/dt = (theta_inf - theta) / tau, as Alonso's coating model of the thesis gives
for a constant collision rate (eq 4.50 of the thesis with n = 1: the rate of new coverage falls
with the covered fraction). The fit reduces a curve from coating.coverage, or measured points,
to two numbers that can be compared across runs: the attainable coverage theta_inf [1] and the
time constant tau [s]. Least squares in theta: for a given tau the best theta_inf is linear
(closed form), so only tau is searched, on a log grid and then by golden section; the search is
deterministic.
"""

import math

# numpy is imported inside the functions that use it, not here: every `maic plugins`, `validate`
# and `run` imports this module to read COMPONENTS, and numpy's import alone (~0.1 s) would then
# be most of their time.

VERSION = "1"


def _best_theta_inf(t, y, tau):
    import numpy as np

    f = 1.0 - np.exp(-t / tau)
    ff = float(np.dot(f, f))
    theta_inf = float(np.dot(f, y)) / ff if ff > 0 else 0.0
    r = y - theta_inf * f
    return theta_inf, float(np.dot(r, r))


def fit_first_order(t, y):
    """(theta_inf, tau, sse) of the least-squares fit of theta_inf (1 - exp(-t/tau)) to (t, y)."""
    import numpy as np

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    span = float(t.max())
    grid = np.logspace(math.log10(span) - 4, math.log10(span) + 3, 141)  # tau in s
    sse = [_best_theta_inf(t, y, tau)[1] for tau in grid]
    k = int(np.argmin(sse))
    lo, hi = math.log(grid[max(k - 1, 0)]), math.log(grid[min(k + 1, len(grid) - 1)])
    g = (math.sqrt(5.0) - 1.0) / 2.0  # golden section on log tau
    a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    fa, fb = _best_theta_inf(t, y, math.exp(a))[1], _best_theta_inf(t, y, math.exp(b))[1]
    for _ in range(80):
        if fa < fb:
            hi, b, fb = b, a, fa
            a = hi - g * (hi - lo)
            fa = _best_theta_inf(t, y, math.exp(a))[1]
        else:
            lo, a, fa = a, b, fb
            b = lo + g * (hi - lo)
            fb = _best_theta_inf(t, y, math.exp(b))[1]
    tau = math.exp(0.5 * (lo + hi))
    theta_inf, s = _best_theta_inf(t, y, tau)
    return theta_inf, tau, s


def run(params, inputs):
    import numpy as np

    curve = inputs["coverage"]
    t = np.asarray(curve[params["time_column"]], dtype=float)
    y = np.asarray(curve[params["coverage_column"]], dtype=float)
    keep = np.isfinite(t) & np.isfinite(y) & (t > 0)
    if keep.sum() < 3:
        raise ValueError(f"coverage_fit needs at least 3 points with t > 0, got {int(keep.sum())}")
    t, y = t[keep], y[keep]
    theta_inf, tau, sse = fit_first_order(t, y)
    model = theta_inf * (1.0 - np.exp(-t / tau))
    return {
        "fit": {"t": (t, "s"), "theta": (y, "1"), "theta_fit": (model, "1"),
                "residual": (y - model, "1")},
        "tau": (tau, "s"),
        "theta_inf": (theta_inf, "1"),
        "rms": (math.sqrt(sse / len(t)), "1"),
    }


COMPONENTS = [{
    "name": "first_order",
    "version": "1",
    "doc": "Fits theta_inf (1 - exp(-t/tau)) to a coverage curve (least squares in theta)",
    "params": [
        {"name": "time_column", "type": "string", "default": "t",
         "doc": "the curve's time column [s]"},
        {"name": "coverage_column", "type": "string", "default": "theta",
         "doc": "the curve's coverage column [1] (coating.coverage: theta)"},
    ],
    "inputs": [{"name": "coverage", "doc": "a coverage curve, e.g. coating.coverage's coverage"}],
    "outputs": [
        {"name": "fit", "columns": {"t": "s", "theta": "1", "theta_fit": "1", "residual": "1"},
         "doc": "the points fitted, the fitted curve and the residuals"},
        {"name": "tau", "scalar": "s", "doc": "time constant of the fit"},
        {"name": "theta_inf", "scalar": "1", "doc": "attainable coverage of the fit"},
        {"name": "rms", "scalar": "1", "doc": "root mean square residual"},
    ],
    "run": run,
}]
