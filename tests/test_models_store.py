"""Model files (:mod:`aepromp.models.store`): ``model.pt`` and ``model.json`` beside it."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest
import torch

from aepromp.models.autoencoders import AEConfig, build_autoencoder, load_model, save_model
from aepromp.models.baselines import BaselineConfig, build_baseline
from aepromp.models.store import config_path, load_module, save_module
from model_helpers import CONFIGS, config_id, generator, smooth_trajectories


@pytest.fixture(scope="module")
def x() -> torch.Tensor:
    """Smooth random trajectories (B, T, 75)."""
    return smooth_trajectories()


@pytest.mark.parametrize("cfg", CONFIGS, ids=config_id)
def test_save_load_round_trip(cfg: AEConfig, x: torch.Tensor, tmp_path) -> None:
    torch.manual_seed(0)
    saved = build_autoencoder(cfg).eval()
    save_model(saved, tmp_path / "ae" / "model.pt")
    assert {p.name for p in (tmp_path / "ae").iterdir()} == {"model.pt", "model.json"}
    loaded = load_model(tmp_path / "ae" / "model.pt")
    assert loaded.config == cfg
    assert not loaded.training
    # a per-action model: compare the models of its first action
    model, loaded = (m.member(cfg.actions[0]) if cfg.actions else m for m in (saved, loaded))
    assert torch.equal(loaded.encode(x), model.encode(x))
    z = model.encode(x)
    assert torch.equal(loaded.decode(z, generator(0)), model.decode(z, generator(0)))


def test_save_writes_the_config_beside_the_state_dict(tmp_path: Path) -> None:
    model = build_baseline(BaselineConfig("gru", latent=3, hidden=5, layers=1))
    path = tmp_path / "deep" / "er" / "model.pt"
    save_module(model, path)
    assert config_path(path) == tmp_path / "deep" / "er" / "model.json"
    assert sorted(p.name for p in path.parent.iterdir()) == ["model.json", "model.pt"]
    written = json.loads(config_path(path).read_text())
    assert written == json.loads(json.dumps(dataclasses.asdict(model.config)))
    loaded = load_module(path, BaselineConfig, build_baseline)
    assert loaded.config == model.config and not loaded.training
    for a, b in zip(loaded.state_dict().values(), model.state_dict().values(), strict=True):
        assert torch.equal(a, b)


@pytest.mark.parametrize("name", ["model", "model.json", "model.pt/inner"])
def test_save_refuses_a_path_that_is_not_a_pt_file(tmp_path: Path, name: str) -> None:
    model = build_autoencoder(AEConfig("linear", latent=2, hidden=4))
    expected = re.escape(f"a .pt file to save the model to, got {tmp_path / name}")
    with pytest.raises(ValueError, match=expected):
        save_model(model, tmp_path / name)
    assert list(tmp_path.iterdir()) == []


def test_load_of_a_missing_file_names_it(tmp_path: Path) -> None:
    path = tmp_path / "ae" / "model.pt"
    with pytest.raises(FileNotFoundError, match=re.escape(f"no model file {path}")):
        load_model(path)
    save_model(build_autoencoder(AEConfig("linear", latent=2, hidden=4)), path)
    config_path(path).unlink()  # the state dict alone does not say what to build
    with pytest.raises(FileNotFoundError, match=re.escape(f"no model file {config_path(path)}")):
        load_model(path)
