"""Model files: ``model.pt`` (the state dict) and ``model.json`` (the config dataclass)."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import torch
from torch import nn

M = TypeVar("M", bound=nn.Module)


def save_module(model: nn.Module, directory: str | Path) -> None:
    """Write ``directory/model.pt`` and ``directory/model.json`` (``model.config``)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    torch.save(model.state_dict(), directory / "model.pt")
    config = json.dumps(dataclasses.asdict(model.config), indent=2, sort_keys=True)
    (directory / "model.json").write_text(config + "\n")


def load_module(directory: str | Path, config_type: type, build: Callable[[Any], M]) -> M:
    """The model saved by :func:`save_module` in ``directory``, rebuilt by ``build`` from its
    ``config_type`` config, in eval mode."""
    directory = Path(directory)
    config = config_type(**json.loads((directory / "model.json").read_text()))
    model = build(config)
    state = torch.load(directory / "model.pt", map_location="cpu", weights_only=True)
    model.load_state_dict(state)
    return model.eval()
