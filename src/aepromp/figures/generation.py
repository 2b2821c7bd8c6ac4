"""The draw functions of the motion-generation section (thesis section 4.5): figures
4.18-4.21, the quality figure and the metrics' sensitivity figure."""

from __future__ import annotations

from ..actions import action_label
from ..generation.sensitivity import responses
from ..plots import generation as plots
from ..plots.sensitivity import fig_metric_sensitivity
from ..plots.skeleton import strips_figure
from ..plots.timing import fig4_18_generation_time
from . import facts
from .draw import Drawn, FigureInputs
from .select import example_rows, generation_rows


def timing(inputs: FigureInputs) -> Drawn:
    """Thesis figure 4.18, with the joint-space ProMP as the reference line."""
    table = inputs.tables["generation_timing"]
    figure = fig4_18_generation_time(table, facts.joint_promp_seconds(table))
    return Drawn(figure, facts.generation_timing_facts(table))


def pictures(inputs: FigureInputs) -> Drawn:
    """Thesis figures 4.19-4.21: the generated motions of the action of ``figures.actions``."""
    seed, action = inputs.settings["generation.examples_seed"], str(inputs.action)
    examples = example_rows(inputs.tables["generation_examples"], seed, action)
    quality = generation_rows(inputs.tables["generation"], seed, action)
    strips = plots.example_strips(examples)
    figure = strips_figure(strips, inputs.settings["figures.poses_per_strip"],
                           f"{action_label(action)}: generated motion")  # fmt: skip
    return Drawn(figure, facts.generation_picture_facts(examples, quality, seed))


def quality(inputs: FigureInputs) -> Drawn:
    """The quality of the generated motion, over all actions."""
    table = inputs.tables["generation"]
    rows = generation_rows(table, action="all")
    found = facts.generation_quality_facts(table, inputs.tables["classifier_accuracy"])
    return Drawn(plots.fig_generation_quality(rows),
                 {**found, "k": inputs.settings["generation.nearest_k"]})  # fmt: skip


def magnitude(inputs: FigureInputs) -> Drawn:
    """How far and how fast the generated motion moves, per action, against real motion."""
    table = inputs.tables["generation"]
    return Drawn(plots.fig_generation_magnitude(table), facts.magnitude_facts(table))


def sensitivity(inputs: FigureInputs) -> Drawn:
    """The quality metrics' response to graded corruptions of real test motion."""
    table = inputs.tables["metric_sensitivity"]
    checked = responses(table)
    return Drawn(fig_metric_sensitivity(table, checked), facts.sensitivity_facts(table, checked))
