"""Skeleton-aware decoders of latent frames (not in the thesis: its future work, sections 6.2
and 5): a graph neural network over the 25-joint Kinect tree, and a forward-kinematic head.

Both decode every latent frame on its own (like the linear decoder of fig. 3.1a) into the
frame's joints, ``(B, T, latent) -> (B, T, 75)`` (joint-major x, y, z):

1. ``z_t`` is lifted to one feature vector per joint, ``Linear(latent, 25 c)`` and a leaky
   ReLU (``c`` = the AE's ``hidden``);
2. two graph convolutions over the tree (Kipf and Welling, "Semi-supervised classification
   with graph convolutional networks", ICLR 2017): ``H' = LeakyReLU(A_hat H W + b)`` with the
   symmetrically normalised adjacency of the bones of :data:`aepromp.skeleton.BONES` plus
   self-loops, ``A_hat = D^-1/2 (A + I) D^-1/2``: a joint mixes its parent's and children's
   features (the thesis' "the position of the ankle is also dependent on where the knee and
   hip joints are", section 6.2);
3. a linear head gives per joint a 3-vector: the root's (spine base) position and for every
   other joint the vector of its bone from its parent;
4. the joints are placed from the root outward, ``x_child = x_parent + bone`` (the ancestor
   matrix of the tree, rooted at the spine base as in Shi et al., "Skeleton-based action
   recognition with directed graph neural networks", CVPR 2019), so that a joint moves with
   every joint above it.

The forward-kinematic head (``fk=True``) keeps only the bone vectors' directions and gives
every bone its length (the thesis' "stretching of an arm to perform a throwing motion",
section 6.2): from ``bone_lengths`` passed to :meth:`GraphDecoder.forward` (prediction: each
trajectory's observed frames'; generation: the mean of the action's demonstrations;
:func:`aepromp.spaces.with_bones`), else the training motion's mean lengths
(:meth:`GraphDecoder.set_bone_lengths`, which training calls). Bone lengths are then exact
by construction.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor, nn

from ..skeleton import BONES, N_JOINTS, bone_lengths

#: Graph convolutions of the decoder.
GRAPH_LAYERS = 2
#: Below this norm a bone direction is taken as it is (no division by ~0).
MIN_BONE_NORM = 1e-6


def normalised_adjacency() -> Tensor:
    """``D^-1/2 (A + I) D^-1/2`` of the undirected Kinect tree ``(25, 25)`` (Kipf and
    Welling 2017, eq. 2)."""
    adjacency = torch.eye(N_JOINTS, dtype=torch.float64)
    for parent, child in BONES:
        adjacency[parent, child] = adjacency[child, parent] = 1.0
    scale = adjacency.sum(dim=1).rsqrt()
    return (scale[:, None] * adjacency * scale[None, :]).float()


def ancestor_matrix() -> Tensor:
    """``M`` ``(25, 25)`` with ``M[j, i] = 1`` if joint ``i`` is ``j`` or one of its
    ancestors: ``M @ bones`` places every joint at the root plus the bones on its path."""
    parent = {child: p for p, child in BONES}
    matrix = torch.zeros(N_JOINTS, N_JOINTS)
    for joint in range(N_JOINTS):
        node = joint
        matrix[joint, node] = 1.0
        while node in parent:
            node = parent[node]
            matrix[joint, node] = 1.0
    return matrix


def mean_bone_lengths(joints: np.ndarray | Tensor) -> Tensor:
    """Mean length of each of the 24 bones over the frames of every trajectory:
    ``(B, T, 75) -> (B, 24)`` float32 (:func:`aepromp.skeleton.bone_lengths`)."""
    x = np.asarray(joints.detach() if isinstance(joints, Tensor) else joints)
    per_frame = bone_lengths(x.reshape(*x.shape[:-1], N_JOINTS, 3))
    return torch.as_tensor(per_frame.mean(axis=-2), dtype=torch.float32)


class GraphDecoder(nn.Module):
    """The graph decoder of the module docstring; ``fk``: the forward-kinematic head."""

    def __init__(self, latent: int, hidden: int, n_output: int, fk: bool) -> None:
        super().__init__()
        if n_output != 3 * N_JOINTS:
            raise ValueError(f"a skeleton decoder outputs {3 * N_JOINTS} coordinates, "
                             f"got n_output={n_output}")  # fmt: skip
        self.fk = fk
        self.lift = nn.Linear(latent, N_JOINTS * hidden)
        self.convolutions = nn.ModuleList(nn.Linear(hidden, hidden) for _ in range(GRAPH_LAYERS))
        self.head = nn.Linear(hidden, 3)
        self.register_buffer("adjacency", normalised_adjacency(), persistent=False)
        self.register_buffer("ancestors", ancestor_matrix(), persistent=False)
        children = torch.tensor([child for _, child in BONES])
        self.register_buffer("bone_children", children, persistent=False)
        if fk:  # the FK head's default bone lengths (m): 1 until set_bone_lengths; saved
            self.register_buffer("mean_lengths", torch.ones(len(BONES)))

    def set_bone_lengths(self, lengths: Tensor | np.ndarray) -> None:
        """The default bone lengths ``(24,)`` (m): those of the training motion."""
        lengths = torch.as_tensor(lengths, dtype=torch.float32).reshape(-1)
        if lengths.shape != (len(BONES),) or not bool(torch.isfinite(lengths).all()):
            raise ValueError(f"bone lengths must be {len(BONES)} finite values, got {lengths}")
        self.mean_lengths.copy_(lengths)

    def bones(self, z: Tensor) -> Tensor:
        """The head's output ``(B, T, 25, 3)``: the root position, then per joint the vector
        of its bone from its parent."""
        # decoding (no gradients) activates in place: the 25 joints' features are the
        # decoder's largest tensors (a quarter less time); in training in place is slower
        inplace = not torch.is_grad_enabled()
        lifted = nn.functional.leaky_relu(self.lift(z), inplace=inplace)
        features = lifted.reshape(*z.shape[:-1], N_JOINTS, -1)
        for convolution in self.convolutions:
            features = nn.functional.leaky_relu(convolution(self.adjacency @ features),
                                                inplace=inplace)  # fmt: skip
        return self.head(features)

    def forward(
        self, z: Tensor, generator: torch.Generator | None = None,
        bone_lengths: Tensor | None = None,
    ) -> Tensor:  # fmt: skip
        """Joints ``(B, T, 75)`` of latent frames ``(B, T, latent)``; ``bone_lengths``
        ``(B, 24)`` or ``(24,)`` for the FK head (None: the training mean). Draws nothing."""
        vectors = self.bones(z)
        if self.fk:
            vectors = self._with_lengths(vectors, bone_lengths)
        joints = self.ancestors @ vectors  # every joint: the root plus the bones above it
        return joints.reshape(*z.shape[:-1], 3 * N_JOINTS)

    def _with_lengths(self, vectors: Tensor, bone_lengths: Tensor | None) -> Tensor:
        lengths = self.mean_lengths if bone_lengths is None else bone_lengths
        lengths = torch.as_tensor(lengths, dtype=vectors.dtype, device=vectors.device)
        if lengths.ndim == 2:  # per trajectory: broadcast over its frames
            lengths = lengths[:, None, :]
        bones = vectors[..., self.bone_children, :]
        unit = bones / bones.norm(dim=-1, keepdim=True).clamp_min(MIN_BONE_NORM)
        return vectors.index_copy(vectors.ndim - 2, self.bone_children, unit * lengths[..., None])
