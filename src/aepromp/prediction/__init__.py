"""Movement prediction (thesis section 4.4), with its gaps closed.

Per action, a ProMP fitted on the action's demonstrations encoded into a space (the latent
space of a trained autoencoder, or the joint space itself) observes the first ``k`` frames of
every test trajectory and continues them to ``T`` frames: the posterior mean (thesis eq.
2.14), or the mean error of posterior samples (eq. 2.15). The observed frames followed by the
predicted ones are decoded as one sequence, so that a recurrent decoder is warmed up on the
observation, and only the predicted frames are scored against the true aligned skeleton: the
joint-space MSE (m^2), the latent-space MSE, and the MSE per predicted frame (the error over
the horizon, Martinez et al. 2017). The baselines run through the same protocol.

- :mod:`~aepromp.prediction.predictors`: the ProMP's posterior mean and samples, zero and
  constant velocity, the learned baselines' rollout;
- :mod:`~aepromp.prediction.protocol`: predict, decode and score one batch;
- :mod:`~aepromp.prediction.calibration`: coverage, width, NLL and CRPS of a Gaussian
  prediction, and split-conformal bands;
- :mod:`~aepromp.prediction.uncertainty`: the ProMP's noise model chosen on the calibration
  performers, and the raw, model and conformal variants of a predictive distribution;
- :mod:`~aepromp.prediction.cases`: the demonstrations and test batches per action;
- :mod:`~aepromp.prediction.rows`: the rows of the prediction table and their keys;
- :mod:`~aepromp.prediction.compare`: the trajectories every compared method scored, and
  each method's failure rate;
- :mod:`~aepromp.prediction.experiments`: the protocol, the baselines and the basis sweep in
  one space, the tables of ``aepromp predict`` and ``aepromp predict-baselines``;
- :mod:`~aepromp.prediction.pictures`: the prediction pictures (figures 4.14-4.17).

Timing (figure 4.8) is :mod:`aepromp.timing`.
"""
