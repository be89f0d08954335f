"""The mean of a seed ensemble, its standard deviation and the 95 % interval of the mean
(Student t), over the finite values of a list (None and NaN, a run without that answer, are
left out)."""

import math

# Two-sided 95 % Student t quantiles by degrees of freedom, where SciPy is missing.
T95_TABLE = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
             9: 2.262, 10: 2.228}


def t95(dof):
    """The two-sided 95 % Student t quantile for `dof` degrees of freedom (SciPy's; without
    it the table's, and the normal 1.96 past it)."""
    try:
        from scipy.stats import t

        return float(t.ppf(0.975, dof))
    except ImportError:
        return T95_TABLE.get(dof, 1.96)


def mean_sd(values):
    """(mean, sample standard deviation, n) of the finite values; the deviation is NaN below
    two values, both NaN with none."""
    values = [v for v in values if v is not None and math.isfinite(v)]
    n = len(values)
    if n == 0:
        return math.nan, math.nan, 0
    mean = sum(values) / n
    if n < 2:
        return mean, math.nan, n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)), n


def ci95_half_width(sd, n):
    """The half-width of the 95 % interval of the mean of n values of standard deviation sd
    (t sd / sqrt(n)); NaN below two values."""
    return t95(n - 1) * sd / math.sqrt(n) if n >= 2 else math.nan


def mean_ci(values):
    """(mean, half-width of its 95 % interval, n) of the finite values; the half-width is NaN
    below two values."""
    mean, sd, n = mean_sd(values)
    return mean, ci95_half_width(sd, n), n
