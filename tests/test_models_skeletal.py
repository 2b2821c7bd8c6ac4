"""The thesis' future-work autoencoders (chapter 6): nonlinear PCA, the skeleton-graph decoder
and its forward-kinematic head (:mod:`aepromp.models.skeletal`)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from aepromp.models.autoencoders import AEConfig, build_autoencoder, load_model, save_model
from aepromp.models.skeletal import (
    GraphDecoder,
    ancestor_matrix,
    mean_bone_lengths,
    normalised_adjacency,
)
from aepromp.skeleton import BONES, JOINT, N_JOINTS
from aepromp.train import TrainConfig, train_autoencoder
from conftest import pose

FUTURE = ("nlpca", "graph", "graph_fk")


def _motion(n: int = 6, frames: int = 12, seed: int = 0) -> np.ndarray:
    """Standing poses with a little noise, ``(n, frames, 75)`` float32."""
    rng = np.random.default_rng(seed)
    base = pose().reshape(-1)
    return (base + 0.02 * rng.normal(size=(n, frames, base.size))).astype(np.float32)


@pytest.mark.parametrize("model", FUTURE)
def test_future_models_map_frames_to_the_latent_space_and_back(model):
    ae = build_autoencoder(AEConfig(model, latent=4, hidden=8))
    x = _motion()
    ae.fit_skeleton(x)
    z = ae.encode(x)
    assert z.shape == (6, 12, 4) and ae.decode(z).shape == x.shape
    assert ae.config.init_state == "zeros" and not ae.config.recurrent_decoder
    # frame by frame: a frame's latent vector and joints do not depend on the other frames
    np.testing.assert_allclose(ae.decode(z[:, 3:4]).numpy(), ae.decode(z)[:, 3:4].numpy(),
                               rtol=1e-6, atol=1e-6)  # fmt: skip


def test_nlpca_adds_a_tanh_layer_on_each_side_of_the_linear_bottleneck():
    ae = build_autoencoder(AEConfig("nlpca", latent=4, hidden=8))
    linear = build_autoencoder(AEConfig("linear", latent=4, hidden=8))
    for side in (ae.encoder.net, ae.decoder.net):
        kinds = [type(layer).__name__ for layer in side]
        assert kinds == ["Linear", "Tanh", "Linear", "Tanh", "Linear"]
    assert len(ae.encoder.net) == len(linear.encoder.net) + 2


def test_the_graph_convolution_mixes_a_joint_with_its_neighbours_only():
    adjacency = normalised_adjacency().double()
    neighbours = {j: {j} for j in range(N_JOINTS)}
    for parent, child in BONES:
        neighbours[parent].add(child)
        neighbours[child].add(parent)
    for joint in range(N_JOINTS):
        assert set(np.flatnonzero(adjacency[joint].numpy())) == neighbours[joint]
    np.testing.assert_allclose(adjacency.numpy(), adjacency.numpy().T)
    degree = np.array([len(neighbours[j]) for j in range(N_JOINTS)], dtype=float)
    wrist, hand = JOINT["wrist_right"], JOINT["hand_right"]
    assert adjacency[wrist, hand] == pytest.approx(1 / np.sqrt(degree[wrist] * degree[hand]))


def test_a_joint_is_its_parent_plus_its_bone():
    """The graph decoder places every joint at its parent plus the head's bone vector: moving
    the elbow's bone moves the forearm and hand by as much and nothing else."""
    decoder = GraphDecoder(latent=4, hidden=8, n_output=75, fk=False)
    z = torch.randn(2, 3, 4, generator=torch.Generator().manual_seed(1))
    vectors = decoder.bones(z).detach()
    joints = decoder(z).detach().reshape(2, 3, N_JOINTS, 3)
    np.testing.assert_allclose(joints[..., 0, :], vectors[..., 0, :], rtol=1e-6)
    for parent, child in BONES:
        np.testing.assert_allclose(joints[..., child, :] - joints[..., parent, :],
                                   vectors[..., child, :], rtol=1e-5, atol=1e-6)  # fmt: skip
    moved = vectors.clone()
    moved[..., JOINT["elbow_right"], :] += torch.tensor([0.1, -0.2, 0.3])
    shifted = (ancestor_matrix() @ moved - ancestor_matrix() @ vectors).numpy()
    below = {"elbow_right", "wrist_right", "hand_right", "hand_tip_right", "thumb_right"}
    for name, joint in JOINT.items():
        expected = [0.1, -0.2, 0.3] if name in below else [0.0, 0.0, 0.0]
        np.testing.assert_allclose(shifted[..., joint, :], np.broadcast_to(expected, (2, 3, 3)),
                                   atol=1e-6, err_msg=name)  # fmt: skip


def test_the_fk_head_gives_every_bone_its_length_exactly():
    ae = build_autoencoder(AEConfig("graph_fk", latent=4, hidden=8))
    x = _motion()
    untrained = mean_bone_lengths(ae.decode(ae.encode(x)).reshape(-1, 1, 75)).numpy()
    np.testing.assert_allclose(untrained, 1.0, rtol=1e-5)  # until training sets them
    ae.fit_skeleton(x)
    frames = ae.decode(ae.encode(x)).numpy()
    per_frame = mean_bone_lengths(frames.reshape(-1, 1, 75)).numpy()  # every frame on its own
    expected = np.broadcast_to(mean_bone_lengths(x).mean(0), per_frame.shape)
    np.testing.assert_allclose(per_frame, expected, rtol=1e-5)
    given = torch.rand(6, len(BONES), generator=torch.Generator().manual_seed(2)) + 0.05
    placed = ae.decoder(ae.encode(x), bone_lengths=given).detach().numpy()
    for trajectory in range(6):
        lengths = mean_bone_lengths(placed[trajectory].reshape(-1, 1, 75)).numpy()
        np.testing.assert_allclose(lengths, np.broadcast_to(given[trajectory], lengths.shape),
                                   rtol=1e-5)  # fmt: skip


def test_the_fk_lengths_are_saved_with_the_model(tmp_path):
    ae = build_autoencoder(AEConfig("graph_fk", latent=4, hidden=8))
    ae.fit_skeleton(_motion())
    save_model(ae, tmp_path / "model.pt")
    loaded = load_model(tmp_path / "model.pt")
    x = _motion(seed=3)
    np.testing.assert_array_equal(loaded.reconstruct(x).numpy(), ae.eval().reconstruct(x).numpy())
    with pytest.raises(ValueError, match="24 finite values"):
        ae.decoder.set_bone_lengths(np.ones(23))


@pytest.mark.parametrize("model", FUTURE)
def test_future_models_train_deterministically_per_seed(model):
    train, test = _motion(8, seed=4), _motion(4, seed=5)
    runs = [train_autoencoder(AEConfig(model, latent=4, hidden=8),
                              TrainConfig(epochs=2, batch_size=4, seq_len=12, seed=seed),
                              train, test) for seed in (0, 0, 1)]  # fmt: skip
    weights = [torch.cat([p.detach().reshape(-1) for p in r.model.parameters()]) for r in runs]
    assert torch.equal(weights[0], weights[1]) and not torch.equal(weights[0], weights[2])
    assert np.isfinite(runs[0].history["train_loss"]).all()
    first, last = runs[0].history["train_loss"].iloc[[0, -1]]
    assert last < first


def test_motion_generated_in_the_fk_space_has_the_demonstrations_mean_bone_lengths():
    from aepromp.generation.generators import promp_generator
    from aepromp.spaces import LatentSpace, PrompSettings

    ae = build_autoencoder(AEConfig("graph_fk", latent=4, hidden=8))
    ae.fit_skeleton(_motion(seed=6))
    demos = _motion(5, seed=7) * np.float32(1.1)  # a taller performer than the training's
    settings = PrompSettings(basis="gaussian", n_basis=5, width=0.05, noise=1e-6,
                             shrinkage=1e-3, ridge=1e-6)  # fmt: skip
    motion = promp_generator(LatentSpace(ae.eval(), seed=0), demos, settings)(3, 0)
    lengths = mean_bone_lengths(motion.reshape(-1, 1, 75)).numpy()
    expected = mean_bone_lengths(demos).mean(0).numpy()
    np.testing.assert_allclose(lengths, np.broadcast_to(expected, lengths.shape), rtol=1e-5)
    assert not np.allclose(expected, mean_bone_lengths(_motion(seed=6)).mean(0).numpy(), rtol=0.05)


def test_a_prediction_in_the_fk_space_keeps_the_observed_frames_mean_bone_lengths():
    from aepromp.prediction.predictors import zero_velocity
    from aepromp.prediction.protocol import predict
    from aepromp.spaces import LatentSpace

    ae = build_autoencoder(AEConfig("graph_fk", latent=4, hidden=8))
    ae.fit_skeleton(_motion(seed=8))
    scale = np.array([0.9, 1.0, 1.15], dtype=np.float32)[:, None, None]  # three performers
    trajectories = _motion(3, seed=9) * scale
    joints = predict(LatentSpace(ae.eval(), seed=0), zero_velocity(12), trajectories, 4).joints
    for trajectory in range(3):
        lengths = mean_bone_lengths(joints[trajectory].reshape(-1, 1, 75)).numpy()
        expected = mean_bone_lengths(trajectories[trajectory : trajectory + 1, :4]).numpy()
        np.testing.assert_allclose(lengths, np.broadcast_to(expected, lengths.shape), rtol=1e-5)
