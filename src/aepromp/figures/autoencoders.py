"""The draw functions of the autoencoder section (thesis section 4.3): figures 4.2-4.6, A.2,
A.3, the init-state comparison and the main models over their seeds."""

from __future__ import annotations

from ..models.registry import RECURRENT_DECODERS
from ..plots import autoencoders as plots
from . import facts
from .draw import Drawn, FigureInputs
from .select import ae_rows, latent2d_rows


def _rows(inputs: FigureInputs, experiment: str, metric: str = "mse", **kwargs):
    grid, runs = inputs.tables["ae_grid"], inputs.tables["ae_runs"]
    return ae_rows(grid, runs, experiment, metric, inputs.figure, **kwargs)


def latent_hidden(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.2."""
    rows = _rows(inputs, "latent_hidden")
    return Drawn(plots.fig4_2_latent_hidden(rows), facts.run_facts(rows, ["latent", "hidden"]))


def batch_seq(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.3."""
    rows = _rows(inputs, "batch_seq")
    return Drawn(plots.fig4_3_batch_seq(rows), facts.run_facts(rows, ["batch_size", "seq_len"]))


def kl(inputs: FigureInputs, model: str) -> Drawn:
    """Thesis figures 4.4 (``model`` lstm_vae) and 4.5 (lstm_vae_linear)."""
    rows = _rows(inputs, "kl", models=[model])
    return Drawn(plots.fig_kl(rows, model), facts.run_facts(rows, ["kl_factor"]))


def latent2d(inputs: FigureInputs) -> Drawn:
    """Thesis figures 4.6, A.2 and A.3 (the action of ``figures.actions``)."""
    rows = latent2d_rows(inputs.tables["ae_latent2d"], str(inputs.action), inputs.figure)
    return Drawn(plots.fig_latent2d(rows), facts.latent2d_facts(rows))


def init_state(inputs: FigureInputs) -> Drawn:
    """The per-frame error of the recurrent decoders by initial state (random, the
    thesis' and the main setting; zeros; learned)."""
    models = RECURRENT_DECODERS
    frames = _rows(inputs, "init_state", "mse_frame", models=models)
    first = _rows(inputs, "init_state", "mse_first", models=models)
    mse = _rows(inputs, "init_state", models=models)
    return Drawn(plots.fig_init_state(frames, first), facts.run_facts(mse, ["init_state"]))


def main_seeds(inputs: FigureInputs) -> Drawn:
    """The main models over their seeds."""
    rows = _rows(inputs, "main")
    return Drawn(plots.fig_main_seeds(rows), facts.run_facts(rows))
