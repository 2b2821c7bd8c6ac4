"""Model files: ``model.pt`` (the state dict) and, beside it, ``model.json`` (the config
dataclass). Every save and load takes the path of the ``model.pt`` file, which is what the
pipeline's rules name."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import torch
from torch import nn

M = TypeVar("M", bound=nn.Module)


def config_path(model_path: str | Path) -> Path:
    """The ``model.json`` beside the state dict ``model_path``."""
    return Path(model_path).with_suffix(".json")


def save_module(model: nn.Module, path: str | Path) -> None:
    """Write the state dict to ``path`` (a ``.pt`` file, parents created) and the config
    (``model.config``) beside it (:func:`config_path`)."""
    path = Path(path)
    if path.suffix != ".pt":
        raise ValueError(f"expected the path of a .pt file to save the model to, got {path}")
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(model.state_dict(), path)
    config = json.dumps(dataclasses.asdict(model.config), indent=2, sort_keys=True)
    config_path(path).write_text(config + "\n")


def load_module(path: str | Path, config_type: type, build: Callable[[Any], M]) -> M:
    """The model saved by :func:`save_module` at ``path``, rebuilt by ``build`` from its
    ``config_type`` config, in eval mode."""
    path = Path(path)
    for needed in (path, config_path(path)):
        if not needed.is_file():
            raise FileNotFoundError(f"no model file {needed} (train the model first)")
    config = config_type(**json.loads(config_path(path).read_text()))
    model = build(config)
    state = torch.load(path, map_location="cpu", weights_only=True)
    model.load_state_dict(state)
    return model.eval()
