"""Stacked layers (:mod:`aepromp.models.stacked`): every member computes its own module's
function, and the written-out backward passes of the Elman RNN and the GRU are their
gradients."""

from __future__ import annotations

import pytest
import torch
from torch import nn

from aepromp.models import stacked
from aepromp.models.autoencoders import linear_model, nlpca_model

K, B, T, N_IN, H = 3, 4, 6, 5, 7


def _members(build, n: int = K) -> list[nn.Module]:
    torch.manual_seed(0)
    return [build() for _ in range(n)]


def _inputs(*shape: int, dtype=torch.float32) -> torch.Tensor:
    return torch.randn(*shape, generator=torch.Generator().manual_seed(1), dtype=dtype)


@pytest.mark.parametrize("net", [linear_model, nlpca_model])
def test_a_stacked_per_frame_network_is_each_members_network(net) -> None:
    members = _members(lambda: net(N_IN, H, 3))
    parameters = stacked.stack_parameters(members)
    x = _inputs(K, B, T, N_IN)
    out = stacked.sequential(members[0], parameters, "", x)
    for k, member in enumerate(members):
        torch.testing.assert_close(out[k], member(x[k]), rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("cell", [nn.RNN, nn.GRU, nn.LSTM])
@pytest.mark.parametrize("layers", [1, 2])
def test_a_stacked_recurrence_is_each_members_module(cell, layers: int) -> None:
    members = _members(lambda: cell(N_IN, H, num_layers=layers, batch_first=True))
    parameters = stacked.stack_parameters(members)
    x, h0, c0 = _inputs(K, B, T, N_IN), _inputs(K, layers, B, H), _inputs(K, layers, B, H) + 1
    state = (h0, c0) if cell is nn.LSTM else (h0,)
    out = stacked.recurrent(members[0], parameters, "", x, state)
    for k, member in enumerate(members):
        initial = (h0[k], c0[k]) if cell is nn.LSTM else h0[k]
        torch.testing.assert_close(out[k], member(x[k], initial)[0], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("function", [stacked.StackedElman, stacked.StackedGRU])
def test_the_written_out_backward_passes_are_the_gradients(function) -> None:
    gates = 1 if function is stacked.StackedElman else 3
    shapes = [(2, 3, 4, 3), (2, 3, 5), (2, gates * 5, 3), (2, gates * 5, 5), (2, gates * 5),
              (2, gates * 5)]  # fmt: skip
    args = [(0.5 * _inputs(*shape, dtype=torch.float64)).requires_grad_() for shape in shapes]
    assert torch.autograd.gradcheck(function.apply, args)


def test_the_gradients_of_a_stacked_elman_rnn_are_each_members() -> None:
    members = _members(lambda: nn.RNN(N_IN, H, batch_first=True))
    parameters = stacked.stack_parameters(members)
    x, h0 = _inputs(K, B, T, N_IN), _inputs(K, 1, B, H)
    stacked.recurrent(members[0], parameters, "", x, (h0,)).square().sum().backward()
    for k, member in enumerate(members):
        member(x[k], h0[k])[0].square().sum().backward()
        for name, value in member.named_parameters():
            torch.testing.assert_close(parameters[name].grad[k], value.grad,
                                       rtol=1e-5, atol=1e-5)  # fmt: skip


def test_members_are_loaded_back_into_their_modules() -> None:
    members = _members(lambda: nn.Linear(N_IN, H))
    parameters = stacked.stack_parameters(members)
    with torch.no_grad():
        parameters["weight"][1] += 1.0
    fresh = nn.Linear(N_IN, H)
    stacked.load_member(fresh, parameters, 1)
    torch.testing.assert_close(fresh.weight, members[1].weight + 1.0)
    torch.testing.assert_close(fresh.bias, members[1].bias)


def test_only_modules_of_one_structure_and_known_layers_stack() -> None:
    with pytest.raises(ValueError, match="same parameters"):
        stacked.stack_parameters([nn.Linear(N_IN, H), nn.RNN(N_IN, H)])
    net = nn.Sequential(nn.Linear(N_IN, H), nn.ReLU())
    with pytest.raises(ValueError, match="cannot stack a ReLU"):
        stacked.sequential(net, stacked.stack_parameters([net]), "", _inputs(1, B, T, N_IN))
    rnn = nn.RNN(N_IN, H, batch_first=True, nonlinearity="relu")
    state = (_inputs(1, 1, B, H),)
    with pytest.raises(ValueError, match="RNN_RELU"):
        stacked.recurrent(rnn, stacked.stack_parameters([rnn]), "", _inputs(1, B, T, N_IN), state)
    with pytest.raises(ValueError, match="batch-first"):
        stacked.recurrent(nn.GRU(N_IN, H), {}, "", _inputs(1, B, T, N_IN), state)
