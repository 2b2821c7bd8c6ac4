"""The draw functions of the data section: the filter summary, the realism statistics and
thesis figure A.1."""

from __future__ import annotations

from ..actions import action_label
from ..frames import trajectory_tensor
from ..plots.data import filter_summary_figure
from ..plots.realism import data_realism_figure
from ..plots.skeleton import PoseStrip, strips_figure
from ..split import first_demonstrations
from . import facts
from .draw import Drawn, FigureInputs


def filter_summary(inputs: FigureInputs) -> Drawn:
    summary = inputs.tables["filter_summary"]
    return Drawn(filter_summary_figure(summary), facts.filter_summary_facts(summary))


def data_realism(inputs: FigureInputs) -> Drawn:
    table = inputs.tables["data_realism"]
    return Drawn(data_realism_figure(table), facts.realism_facts(table))


def skeleton_samples(inputs: FigureInputs) -> Drawn:
    """Thesis figure A.1: the first ProMP demonstration of every action as a pose strip."""
    ids, tensor = trajectory_tensor(inputs.tables["trajectories"])
    index = {sample_id: i for i, sample_id in enumerate(ids)}
    chosen = first_demonstrations(inputs.tables["split"])
    strips = [
        PoseStrip(action_label(action), tensor[index[sample_id]].reshape(tensor.shape[1], -1, 3))
        for action, sample_id in chosen.items()
    ]
    n_poses = inputs.settings["figures.poses_per_strip"]
    figure = strips_figure(strips, n_poses, "One sample per action (first ProMP demonstration)")
    return Drawn(figure, facts.skeleton_samples_facts(chosen, tensor.shape[1], n_poses))
