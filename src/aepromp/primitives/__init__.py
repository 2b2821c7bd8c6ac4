"""Movement primitives beside the ProMP (:mod:`aepromp.promp`), on its weight machinery.

- ``prodmp.py``: :class:`~aepromp.primitives.prodmp.ProDMP`, the probabilistic dynamic
  movement primitive (Li et al., RA-L 2023), checked against the authors' library
  ``mp_pytorch`` 0.1.4 (``tests/test_prodmp.py``).
"""
