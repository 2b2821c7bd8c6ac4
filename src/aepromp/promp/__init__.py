"""Probabilistic Movement Primitives (ProMPs): fit, condition, sample; batched and stable.

Implements thesis section 2.6 (Baierl 2020, eq. 2.9-2.15) after Paraschos et al.,
"Probabilistic Movement Primitives" (NeurIPS 2013) and "Using probabilistic movement
primitives in robotics" (Autonomous Robots 2018). Float64 throughout.

Files:

- ``bases.py``: the phase, the normalised Gaussian and Von Mises basis functions
  (:data:`BASES`), their cache and the check of the basis settings;
- ``linalg.py``: :func:`robust_cholesky` (growing jitter), the float64 dtype and the
  shared input checks (:func:`check_noise`);
- ``model.py``: :class:`ProMP` (fit, condition, mean predictor, moments, samples,
  likelihood);
- ``fitting.py``: the ridge regression onto the basis and the shrunk Gaussian of the
  demonstrations' weights;
- ``conditioning.py``: the conditioning step: the dense and the low-rank (Woodbury)
  innovation, the lossless compression of observed frames, the observed frame indices and
  :class:`MeanPredictor`.
"""

from .linalg import check_noise, robust_cholesky
from .model import ProMP

__all__ = ["ProMP", "check_noise", "robust_cholesky"]
