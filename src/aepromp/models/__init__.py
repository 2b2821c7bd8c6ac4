"""The neural networks of the pipeline, one module each: :mod:`~aepromp.models.autoencoders`
(Baierl 2020, chapter 3, fig. 3.1), :mod:`~aepromp.models.baselines` (LSTM-3LR and the
residual GRU), :mod:`~aepromp.models.classifier` (the evaluation action classifier),
:mod:`~aepromp.models.store` (their files) and :mod:`~aepromp.models.registry` (their ids,
without torch)."""
