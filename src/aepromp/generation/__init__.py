"""Motion generation (thesis section 4.5) and its measured quality.

- :mod:`~aepromp.generation.generators`: the AE-ProMPs, the joint-space ProMP and LSTM-3LR
  from a random first frame, each ``(n, seed) -> (n, T, 75)`` motion of one action;
- :mod:`~aepromp.generation.metrics`: FID, diversity, multimodality and the skeleton measures
  (numpy only);
- :mod:`~aepromp.generation.quality`: a set of generated motions measured against real motion
  through the action classifier's features and on the skeleton;
- :mod:`~aepromp.generation.examples`: generated motions as rows, frames tables and files;
- :mod:`~aepromp.generation.experiments`: the quality and example tables of one generation
  job, and the ``real`` row.

Timing (figure 4.18) is :mod:`aepromp.timing`.
"""
