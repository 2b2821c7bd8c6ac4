"""A reference ProMP prediction with the ``movement_primitives`` library (DFKI).

The thesis (Baierl 2020) predicted by conditioning a ProMP on the observed frames one at a
time (eq. 2.14 once per frame). :class:`MovementPrimitivesProMP` does that with
``movement_primitives``' own ``ProMP``: the library's ``condition_position`` once per
observed frame, then its ``mean_trajectory``. Built with
:meth:`MovementPrimitivesProMP.from_promp`, it solves the task of an
:class:`aepromp.promp.ProMP` exactly:

- the same phase ``z_t = t / (T - 1)`` and normalised Gaussian basis, centres
  ``linspace(0, 1, n_basis)``, of variance ``h`` (the ProMP's ``width``). The library has
  no width parameter: it sets ``h = -1 / (8 n^2 ln(overlap))`` from an ``overlap``
  (default 0.7, hard-wired in ``condition_position``), so a subclass passes it
  ``overlap = exp(-1 / (8 n^2 h))``;
- the same weight distribution ``N(mu_w, Sigma_w)`` (dimension-major weights in both);
- the same observation noise ``noise * I``.

Conditioning on the frames one at a time is the same posterior as aepromp's joint update,
so the two predictions agree up to rounding; the reference is for timing and cross-checks.

``movement_primitives`` is optional (the ``bench`` extra, pinned in environment.lock):
this module imports without it, :func:`available` says whether it is installed, and
building a reference without it raises :class:`MovementPrimitivesMissingError`.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from .promp import ProMP, check_noise

INSTALL_HINT = "install the bench extra: pip install -e '.[bench]' (pinned in environment.lock)"
LIBRARY_RIDGE = 1e-12  # the default lmbda of movement_primitives' ProMP.weights


class MovementPrimitivesMissingError(ImportError):
    """``movement_primitives`` is needed but not installed."""


def available() -> bool:
    """Whether ``movement_primitives`` can be imported."""
    return version() is not None


def version() -> str | None:
    """The installed ``movement_primitives`` version, or None if it is missing."""
    try:
        import movement_primitives
        import movement_primitives.promp  # noqa: F401  (the part this module uses)
    except ImportError:
        return None
    return movement_primitives.__version__


def basis_overlap(n_basis: int, width: float) -> float:
    """The ``overlap`` for which the library's basis has the variance ``width``.

    The library sets ``h = -1 / (8 n^2 ln(overlap))``, so ``overlap = exp(-1 / (8 n^2 h))``.
    """
    return math.exp(-1.0 / (8.0 * n_basis**2 * width))


class MovementPrimitivesProMP:
    """``movement_primitives``' ProMP, predicting by conditioning frame by frame.

    Build it with :meth:`from_promp` (aepromp's weight distribution) or :meth:`fit` (the
    library's own per-demonstration regression); ``library_promp`` is the library's object.
    """

    def __init__(self, library_promp: Any, n_frames: int | None, noise: float) -> None:
        check_noise(noise)
        self.library_promp = library_promp
        self.n_frames = n_frames
        self.noise = float(noise)

    @classmethod
    def from_promp(cls, promp: ProMP, noise: float = 1e-6) -> MovementPrimitivesProMP:
        """The library's ProMP with ``promp``'s basis and weight distribution.

        ``promp`` is an unbatched aepromp ProMP with a Gaussian basis (the library has no
        Von Mises basis); its ``n_frames`` is the default trajectory length of
        :meth:`predict`.
        """
        if promp.basis != "gaussian":
            raise ValueError(
                f"movement_primitives has only Gaussian bases, got a {promp.basis!r} ProMP"
            )
        if promp.batch_shape:
            raise ValueError(f"from_promp needs an unbatched ProMP, got {promp.batch_shape}")
        library_promp = _library_promp(promp.n_dims, promp.n_basis, promp.width)
        library_promp.from_weight_distribution(
            promp.weight_mean.numpy().copy(), promp.weight_cov.numpy().copy()
        )
        return cls(library_promp, promp.n_frames, noise)

    @classmethod
    def fit(
        cls, demos: np.ndarray, n_basis: int, width: float, noise: float = 1e-6
    ) -> MovementPrimitivesProMP:
        """The library's ProMP fitted to demonstrations ``(N, T, D)`` its own way, quickly.

        The weights of each demonstration are the library's least squares
        (``ProMP.weights`` with its ``lmbda = 1e-12``, computed per dimension, which is the
        same on its block-diagonal basis); the distribution is their mean and sample
        covariance. (The library's EM ``imitate`` takes seconds to minutes per iteration.)
        """
        demos = np.asarray(demos, dtype=np.float64)
        if demos.ndim != 3 or demos.shape[0] < 2 or demos.shape[1] < 2:
            raise ValueError(f"demos must have shape (N >= 2, T >= 2, D), got {demos.shape}")
        n_demos, n_frames, n_dims = demos.shape
        reference = cls(_library_promp(n_dims, n_basis, width), n_frames, noise)
        phi = reference.basis_matrix(n_frames)
        solver = np.linalg.pinv(phi.T @ phi + LIBRARY_RIDGE * np.eye(n_basis)) @ phi.T
        weights = np.einsum("it,ntd->ndi", solver, demos).reshape(n_demos, n_dims * n_basis)
        reference.library_promp.from_weight_distribution(
            weights.mean(axis=0), np.cov(weights, rowvar=False)
        )
        return reference

    def basis_matrix(self, T: int | None = None) -> np.ndarray:
        """The library's normalised basis at the ``T`` frames' phases, ``(T, n_basis)``."""
        return self.library_promp._rbfs_1d_sequence(_phases(self._horizon(T))).T

    def predict(self, obs: np.ndarray, T: int | None = None) -> np.ndarray:
        """The posterior mean of frames ``k..T-1`` given the first ``k``, ``obs`` ``(k, D)``.

        Conditions on one frame at a time (``condition_position`` at phase ``t / (T - 1)``,
        observation covariance ``noise * I``), then evaluates ``mean_trajectory``: an
        array ``(T - k, D)``.
        """
        n_frames = self._horizon(T)
        obs = np.asarray(obs, dtype=np.float64)
        n_dims = self.library_promp.n_dims
        if obs.ndim != 2 or obs.shape[1] != n_dims or not 1 <= obs.shape[0] <= n_frames:
            raise ValueError(
                f"obs must have shape (k, {n_dims}) with 1 <= k <= T = {n_frames}, got {obs.shape}"
            )
        y_cov = self.noise * np.eye(n_dims)
        promp = self.library_promp
        for frame, position in enumerate(obs):
            promp = promp.condition_position(position, y_cov=y_cov, t=frame / (n_frames - 1))
        return promp.mean_trajectory(_phases(n_frames))[len(obs) :]

    def _horizon(self, T: int | None) -> int:
        n_frames = self.n_frames if T is None else T
        if n_frames is None:
            raise ValueError("pass the trajectory length T (this reference has no n_frames)")
        if int(n_frames) != n_frames or n_frames < 2:
            raise ValueError(f"the trajectory length T must be an integer >= 2, got {n_frames}")
        return int(n_frames)


def _phases(n_frames: int) -> np.ndarray:
    """The library's time points of ``n_frames`` frames: the phases ``t / (T - 1)``."""
    return np.linspace(0.0, 1.0, n_frames)


def _library_promp(n_dims: int, n_basis: int, width: float) -> Any:
    """A new library ProMP over ``n_dims`` dimensions with the basis variance ``width``."""
    try:
        from movement_primitives.promp import ProMP as LibraryProMP
    except ImportError as err:
        raise MovementPrimitivesMissingError(
            f"movement_primitives is not installed: {INSTALL_HINT}"
        ) from err
    library_promp = _with_overlap(LibraryProMP)(n_dims, n_basis)
    library_promp.basis_overlap = basis_overlap(n_basis, width)
    return library_promp


@functools.cache
def _with_overlap(library_class: type) -> type:
    """The library's ProMP class with the basis ``overlap`` an attribute of each object."""

    class OverlapProMP(library_class):  # type: ignore[misc, valid-type]
        basis_overlap = 0.7  # the library's default

        def _rbfs_1d_point(self, t: float, t_max: float = 1.0, overlap: Any = None) -> Any:
            return super()._rbfs_1d_point(t, t_max, self.basis_overlap)

        def _rbfs_1d_sequence(
            self, T: np.ndarray, overlap: Any = None, normalize: bool = True
        ) -> Any:
            return super()._rbfs_1d_sequence(T, self.basis_overlap, normalize)

        def condition_position(self, *args: Any, **kwargs: Any) -> Any:
            conditional = super().condition_position(*args, **kwargs)
            conditional.__class__ = type(self)  # the library returns its plain ProMP
            conditional.basis_overlap = self.basis_overlap
            return conditional

    return OverlapProMP
