"""Motion generation (thesis section 4.5) and its measured quality.

- :mod:`~aepromp.generation.generators`: the AE-ProMPs, the joint-space ProMP and LSTM-3LR
  (with and without the action) from a random first frame, each ``(n, seed) -> (n, T, 75)``
  motion of one action;
- :mod:`~aepromp.generation.metrics`: FID, diversity, multimodality, the skeleton and the
  memorisation measures (numpy only); :mod:`~aepromp.generation.distribution`: KID,
  precision and recall, density and coverage;
- :mod:`~aepromp.generation.quality`: a set of motions measured against the reference half
  of the real test motion, through the action classifier's features and on the skeleton;
- :mod:`~aepromp.generation.corruptions` and :mod:`~aepromp.generation.sensitivity`: the
  metrics' response to real motion corrupted on purpose;
- :mod:`~aepromp.generation.examples`: generated motions as rows, frames tables and files;
- :mod:`~aepromp.generation.experiments`: the quality and example tables of one generation
  job, the ``real`` row and the gathered intervals.

Timing (figure 4.18) is :mod:`aepromp.timing`.
"""
