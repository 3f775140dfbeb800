"""The study's statistics, written out so that each can be checked by hand: 95 % t-intervals,
paired and Welch's t-tests, Mann-Whitney U with the Hodges-Lehmann shift and its interval, a
one-factor repeated-measures ANOVA and Bonferroni's adjustment. A p-value that cannot be computed is nan, and `no_variance` tells why
when every difference is the same number (a t-test then has no variance to divide by)."""
import math

import numpy as np
from scipy import stats


def finite(values):
    v = np.asarray(values, dtype=float)
    return v[np.isfinite(v)]


def ci95(diffs):
    """Mean of `diffs` and its 95 % t-interval (nan bounds for fewer than two values)."""
    d = finite(diffs)
    n = len(d)
    m = float(d.mean()) if n else math.nan
    if n < 2:
        return m, math.nan, math.nan
    h = float(stats.t.ppf(0.975, n - 1)) * float(d.std(ddof=1)) / math.sqrt(n)
    return m, m - h, m + h


def no_variance(a, b):
    """True when the paired differences a - b are all the same number (two or more pairs)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return len(d) >= 2 and bool(np.all(d == d[0]))


def paired_p(a, b):
    """Two-sided paired t-test of a against b; nan for fewer than two pairs or when every
    difference is the same (no variance: see `no_variance`)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or no_variance(a, b):
        return math.nan
    return float(stats.ttest_rel(a, b).pvalue)


def welch(a, b):
    """Welch's t-test of mean(a) - mean(b): (difference, 95 % low, high, two-sided p)."""
    a, b = finite(a), finite(b)
    effect = float(a.mean() - b.mean()) if len(a) and len(b) else math.nan
    if len(a) < 2 or len(b) < 2:
        return effect, math.nan, math.nan, math.nan
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    se = math.sqrt(va + vb)
    if se == 0:
        return effect, math.nan, math.nan, math.nan
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    h = float(stats.t.ppf(0.975, dof)) * se
    p = float(stats.ttest_ind(a, b, equal_var=False).pvalue)
    return effect, effect - h, effect + h, p


def mann_whitney(a, b):
    """Difference of medians, median(a) - median(b), and the two-sided Mann-Whitney U p-value
    (scipy's exact distribution for small samples without ties, else the normal approximation);
    nan p for an empty side or when every value is the same."""
    a, b = finite(a), finite(b)
    if not len(a) or not len(b):
        return math.nan, math.nan
    effect = float(np.median(a) - np.median(b))
    if np.all(np.concatenate([a, b]) == a[0]):
        return effect, math.nan
    return effect, float(stats.mannwhitneyu(a, b, alternative="two-sided").pvalue)


def u_counts(m, n):
    """The exact null distribution of the Mann-Whitney U (the number of pairs in which the
    first sample's value is above the second's) for samples of m and n values without ties:
    counts[u] is how many of the C(m + n, m) equally likely orderings give U = u. The largest
    of the m + n values is either the first sample's (above all n: adds n to U) or the
    second's (adds 0), so c(i, j, u) = c(i - 1, j, u - j) + c(i, j - 1, u)."""
    prev = [[1] for _ in range(n + 1)]  # i = 0: U = 0 whatever j
    for i in range(1, m + 1):
        cur = [[1]]  # j = 0: U = 0
        for j in range(1, n + 1):
            c = [0] * (i * j + 1)
            for u, k in enumerate(prev[j]):
                c[u + j] += k
            for u, k in enumerate(cur[j - 1]):
                c[u] += k
            cur.append(c)
        prev = cur
    return prev[n]


# Above this many pairs the exact distribution (O((mn)^2) work) gives way to the normal one.
EXACT_PAIRS = 1000


def hodges_lehmann(a, b, level=0.95):
    """The Hodges-Lehmann shift of a against b -- the median of the m n differences a_i - b_j --
    with its distribution-free interval (Moses): the k-th smallest and k-th largest difference,
    k the largest with P(U <= k - 1) <= (1 - level) / 2 under the exact null distribution of U
    (the normal approximation above EXACT_PAIRS pairs). The interval excludes 0 exactly when
    the exact two-sided Mann-Whitney test rejects at 1 - level (tie-free data). Returns
    (shift, low, high); nan bounds when the samples are too small for any interval."""
    a, b = finite(a), finite(b)
    m, n = len(a), len(b)
    if not m or not n:
        return math.nan, math.nan, math.nan
    d = np.sort(np.subtract.outer(a, b).ravel())
    shift = float(np.median(d))
    alpha = (1.0 - level) / 2.0
    if m * n <= EXACT_PAIRS:
        counts = u_counts(m, n)
        total = sum(counts)
        k, below = 0, 0
        while k < len(counts) and (below + counts[k]) / total <= alpha:
            below += counts[k]
            k += 1
    else:
        z = float(stats.norm.ppf(1.0 - alpha))
        k = int(math.floor(m * n / 2.0 - z * math.sqrt(m * n * (m + n + 1) / 12.0)))
    if k < 1:
        return shift, math.nan, math.nan
    return shift, float(d[k - 1]), float(d[m * n - k])


def rm_anova(table):
    """One-factor repeated-measures ANOVA over the columns (levels) of a subjects x levels
    array: F = (SS_levels / (k - 1)) / (SS_error / ((k - 1)(n - 1))) with SS_error = SS_total -
    SS_levels - SS_subjects; returns p = P(F(k-1, (k-1)(n-1)) > F). nan for fewer than two
    subjects or levels, or no residual variance."""
    y = np.asarray(table, dtype=float)
    if y.ndim != 2 or y.shape[0] < 2 or y.shape[1] < 2 or not np.all(np.isfinite(y)):
        return math.nan
    n, k = y.shape
    grand = y.mean()
    ss_levels = n * float(((y.mean(axis=0) - grand) ** 2).sum())
    ss_subjects = k * float(((y.mean(axis=1) - grand) ** 2).sum())
    ss_error = float(((y - grand) ** 2).sum()) - ss_levels - ss_subjects
    df1, df2 = k - 1, (k - 1) * (n - 1)
    if ss_error <= 1e-12 * max(1.0, float(((y - grand) ** 2).sum())):
        return math.nan
    f = (ss_levels / df1) / (ss_error / df2)
    return float(stats.f.sf(f, df1, df2))


def bonferroni(p, family):
    """p times the number of comparisons, at most 1 (nan stays nan)."""
    return math.nan if math.isnan(p) else min(1.0, p * family)
