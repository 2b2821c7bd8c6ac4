"""One autoencoder per action (not in the thesis: its chapter 5 sees the VAEs map different
actions into one tight region of the latent space, so each action gets a latent space of
its own).

A :class:`PerAction` model holds one :class:`aepromp.models.autoencoders.Autoencoder` per
action, all of the same configuration, each trained on its action's training motion only
(:func:`aepromp.ae_runs.train_run`). Motion is encoded and decoded by the model of its action:
the prediction of an action and the motion generated for it live in that action's space
(:func:`aepromp.spaces.for_action`). The model itself encodes nothing, since an array of
trajectories does not say its action: its ``encode`` and ``decode`` raise.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from torch import nn


class PerAction(nn.Module):
    """The autoencoders ``members`` (action -> :class:`aepromp.models.autoencoders.
    Autoencoder`, which builds this model: not imported here), all of one ``AEConfig``
    whose ``actions`` are theirs, in that order."""

    def __init__(self, members: Mapping[str, nn.Module]) -> None:
        super().__init__()
        configs = {member.config for member in members.values()}
        if len(configs) != 1:
            raise ValueError(f"the models of the actions differ in configuration: {configs}")
        self.config: Any = configs.pop()
        if tuple(members) != self.config.actions:
            raise ValueError(f"models of actions {tuple(members)}, but the configuration has"
                             f" {self.config.actions}")  # fmt: skip
        self.members = nn.ModuleDict(dict(members))

    def member(self, action: str) -> Any:
        """The autoencoder of ``action``; ValueError naming the actions it has."""
        if action not in self.members:
            raise ValueError(f"the {self.config.model} model has no autoencoder of action"
                             f" {action}; it has {', '.join(self.members)}")  # fmt: skip
        return self.members[action]

    def _unrouted(self, *args: Any, **kwargs: Any) -> Any:
        raise ValueError(f"the {self.config.model} model is one autoencoder per action: encode"
                         " and decode with the one of the motion's action (member(action),"
                         " aepromp.spaces.for_action)")  # fmt: skip

    encode = decode = reconstruct = loss = _unrouted
