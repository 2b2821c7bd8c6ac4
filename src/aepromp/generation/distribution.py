"""Distribution metrics of generated motion features (numpy only, float64, deterministic).

FID (:func:`aepromp.generation.metrics.frechet_distance`) compares two Gaussians fitted to
the features; these compare the feature sets themselves:

- :func:`kernel_distance`: KID, the kernel inception distance of Binkowski et al.,
  "Demystifying MMD GANs" (ICLR 2018): the unbiased estimate of the squared maximum mean
  discrepancy (MMD; Gretton et al., "A kernel two-sample test", JMLR 2012) with the cubic
  polynomial kernel k(x, y) = (x.y / d + 1)^3, on all samples (no random subsets), with a
  delete-one jackknife standard error. Unbiased: near 0, and negative about as often as
  positive, when the two sets come from the same distribution;
- :func:`manifold_metrics`: precision and recall of Kynkaanniemi et al., "Improved
  precision and recall metric for assessing generative models" (NeurIPS 2019), and density
  and coverage of Naeem et al., "Reliable fidelity and diversity metrics for generative
  models" (ICML 2020), from k-nearest-neighbour balls around the samples, by the latter's
  reference code (the ``prdc`` package). Precision and density measure fidelity (generated
  samples lie where real ones do), recall and coverage diversity (the real manifold is
  covered), so they tell apart a generator that collapses onto a few modes from one that
  produces off-manifold motion, which FID mixes into one number.

Both raise ``ValueError`` on wrong shapes, too few samples and non-finite values (the checks
of :func:`aepromp.generation.metrics.checked_features`).
"""

from __future__ import annotations

import contextlib
import io

import numpy as np

from .metrics import checked_features

#: The keys of :func:`manifold_metrics`, in table order.
MANIFOLD_METRICS: tuple[str, ...] = ("precision", "recall", "density", "coverage")


def _feature_pair(
    real: np.ndarray, generated: np.ndarray, min_samples: int
) -> tuple[np.ndarray, np.ndarray]:
    """Checked (m, d) and (n, d) feature sets of the same d, each with >= ``min_samples``."""
    real, generated = checked_features(real, "real"), checked_features(generated, "generated")
    if real.shape[1] != generated.shape[1]:
        raise ValueError(
            "real and generated must have the same feature dimension, got"
            f" {real.shape[1]} and {generated.shape[1]}"
        )
    for name, features in (("real", real), ("generated", generated)):
        if len(features) < min_samples:
            raise ValueError(f"{name} needs at least {min_samples} samples, got {len(features)}")
    return real, generated


def _cubic_kernel(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(len(a), len(b)) matrix of the KID kernel (a_i . b_j / d + 1)^3."""
    return (a @ b.T / a.shape[1] + 1.0) ** 3


def kernel_distance(real: np.ndarray, generated: np.ndarray) -> tuple[float, float]:
    """KID (Binkowski et al., ICLR 2018) of the feature sets real (m, d) and generated (n, d),
    each with at least 3 samples: the unbiased estimate of the squared MMD

        sum_{i != j} k(x_i, x_j) / (m (m - 1)) + sum_{i != j} k(y_i, y_j) / (n (n - 1))
            - 2 sum_{i, j} k(x_i, y_j) / (m n)

    with k(x, y) = (x.y / d + 1)^3, on all samples (the paper averages random subsets of
    1000; this is deterministic). Returns (KID, standard error), the error by the delete-one
    jackknife over the m + n samples, sqrt((N - 1) / N * sum_l (KID_(l) - mean)^2) with
    N = m + n and KID_(l) the estimate without sample l. Each KID_(l) follows from the
    kernel matrices' row sums in closed form, O((m + n)^2) in all. KID may be below 0.
    """
    x, y = _feature_pair(real, generated, min_samples=3)
    m, n = len(x), len(y)
    k_xx, k_yy, k_xy = _cubic_kernel(x, x), _cubic_kernel(y, y), _cubic_kernel(x, y)
    rows_xx = k_xx.sum(axis=1) - np.diag(k_xx)  # sum over j != i of k(x_i, x_j)
    rows_yy = k_yy.sum(axis=1) - np.diag(k_yy)
    cross_x, cross_y = k_xy.sum(axis=1), k_xy.sum(axis=0)
    s_xx, s_yy, s_xy = rows_xx.sum(), rows_yy.sum(), cross_x.sum()
    kid = s_xx / (m * (m - 1)) + s_yy / (n * (n - 1)) - 2.0 * s_xy / (m * n)
    without_x = ((s_xx - 2.0 * rows_xx) / ((m - 1) * (m - 2)) + s_yy / (n * (n - 1))
                 - 2.0 * (s_xy - cross_x) / ((m - 1) * n))  # fmt: skip
    without_y = (s_xx / (m * (m - 1)) + (s_yy - 2.0 * rows_yy) / ((n - 1) * (n - 2))
                 - 2.0 * (s_xy - cross_y) / (m * (n - 1)))  # fmt: skip
    deleted = np.concatenate([without_x, without_y])
    total = m + n
    error = np.sqrt((total - 1) / total * np.sum((deleted - deleted.mean()) ** 2))
    return float(kid), float(error)


def _nearest_k(k: int) -> int:
    """``k`` as an int; ValueError unless it is an integer >= 1."""
    if isinstance(k, bool) or not isinstance(k, int | np.integer) or k < 1:
        raise ValueError(f"k must be an integer >= 1, got {k!r}")
    return int(k)


def manifold_metrics(real: np.ndarray, generated: np.ndarray, k: int) -> dict[str, float]:
    """Precision, recall (Kynkaanniemi et al., NeurIPS 2019), density and coverage (Naeem et
    al., ICML 2020) of the feature sets real (m, d) and generated (n, d), each with at least
    ``k + 2`` samples, from the balls around each sample reaching its k-th nearest neighbour of
    the same set (Naeem et al. recommend k = 5):

    - precision: share of generated samples inside some real ball;
    - recall: share of real samples inside some generated ball;
    - density: mean number of real balls holding a generated sample, over k (about 1 for
      the same distribution, above 1 where generated samples crowd around real ones);
    - coverage: share of real balls holding a generated sample.

    Computed by ``prdc.compute_prdc``, the reference code of Naeem et al., without its
    printout and its thread pool (at these sizes the threads cost far more than they save).
    Returns the keys of :data:`MANIFOLD_METRICS` as floats.
    """
    k = _nearest_k(k)
    # the reference code's k-th neighbour distance leaves the sample itself in and reads the
    # (k + 1)-th smallest distance of its row: a set needs at least k + 2 samples
    real, generated = _feature_pair(real, generated, min_samples=k + 2)
    # imported here: prdc imports scikit-learn (about 0.8 s), which only this metric needs
    import joblib
    import prdc

    with contextlib.redirect_stdout(io.StringIO()), joblib.parallel_config(backend="sequential"):
        values = prdc.compute_prdc(real_features=real, fake_features=generated, nearest_k=k)
    return {name: float(values[name]) for name in MANIFOLD_METRICS}
