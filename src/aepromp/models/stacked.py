"""Several models of one architecture run as one: their parameters stacked along a leading
*member* axis ``K``, every member with its own weights, inputs and states (issue 30: the seeds,
KL factors and initial states of one shape of the autoencoder grid, the learned baselines of
every space, trained together instead of one after the other).

A member computes what its own module computes, in another floating-point order: the linear
layers as one batched product per layer (``baddbmm``) and the recurrences of the Elman RNN
(thesis eq. 2.3) and the GRU (Cho et al. 2014, "Learning phrase representations using RNN
encoder-decoder for statistical machine translation", as ``torch.nn.GRU`` states it) as custom
autograd functions whose step is one batched product over the members and whose backward
pass is written out (backpropagation through time; the weight gradients of all steps in one
product). ``torch.nn.RNN`` and ``torch.nn.GRU`` build an autograd node per operation and time
step on the CPU, which costs more than the arithmetic at the grid's sizes. The LSTM (thesis
eq. 2.4) keeps torch's fused kernel (oneDNN's), called once per member on views of the stacked
weights: written out like the others it was not faster (issue 30's note).

Tensors are ``(K, B, T, F)``: members, batch, time, features. Parameters are the stacked state
of the members' modules (:func:`stack_parameters`, names as in their ``state_dict``), written
back into the modules with :func:`load_member`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from torch import Tensor, nn
from torch.autograd.function import FunctionCtx

#: Stacked parameters by the name of the members' ``state_dict`` entry: ``(K, *shape)``.
Parameters = Mapping[str, Tensor]


def stack_parameters(members: Sequence[nn.Module]) -> dict[str, Tensor]:
    """The parameters of ``members`` (modules of one structure) stacked along a new leading
    axis, as new leaf tensors that require gradients: ``name -> (K, *shape)``."""
    names = [name for name, _ in members[0].named_parameters()]
    for member in members[1:]:
        if [name for name, _ in member.named_parameters()] != names:
            raise ValueError("stacked members must have the same parameters")
    return {
        name: torch.stack([dict(m.named_parameters())[name].detach() for m in members])
        .contiguous()
        .requires_grad_()
        for name in names
    }


@torch.no_grad()
def load_member(member: nn.Module, parameters: Parameters, k: int) -> None:
    """Copy member ``k``'s slice of the stacked ``parameters`` into ``member``'s own."""
    for name, value in member.named_parameters():
        value.copy_(parameters[name][k])


def _name(prefix: str, name: object) -> str:
    """The parameter name ``name`` inside the submodule ``prefix`` ("" at the top)."""
    return f"{prefix}.{name}" if prefix else str(name)


def linear(x: Tensor, parameters: Parameters, prefix: str) -> Tensor:
    """``nn.Linear`` of every member: ``x`` ``(K, ..., in)`` times the member's
    ``prefix.weight`` ``(K, out, in)`` plus ``prefix.bias`` ``(K, out)``."""
    weight, bias = parameters[_name(prefix, "weight")], parameters[_name(prefix, "bias")]
    flat = x.reshape(x.shape[0], -1, x.shape[-1])
    out = torch.baddbmm(bias.unsqueeze(1), flat, weight.transpose(1, 2))
    return out.reshape(*x.shape[:-1], weight.shape[1])


#: The element-wise layers of a per-frame network and their functions.
_ACTIVATIONS = {nn.LeakyReLU: lambda m, x: nn.functional.leaky_relu(x, m.negative_slope),
                nn.Tanh: lambda m, x: torch.tanh(x)}  # fmt: skip


def sequential(net: nn.Sequential, parameters: Parameters, prefix: str, x: Tensor) -> Tensor:
    """A per-frame network of linear layers and activations (``net`` names the layers;
    :func:`aepromp.models.autoencoders.linear_model`) for every member."""
    for index, layer in enumerate(net):
        if isinstance(layer, nn.Linear):
            x = linear(x, parameters, _name(prefix, index))
        elif type(layer) in _ACTIVATIONS:
            x = _ACTIVATIONS[type(layer)](layer, x)
        else:
            raise ValueError(f"cannot stack a {type(layer).__name__} layer")
    return x


def recurrent(
    rnn: nn.RNNBase, parameters: Parameters, prefix: str, x: Tensor, state: tuple[Tensor, ...]
) -> Tensor:
    """The outputs ``(K, B, T, H)`` of the top layer of the batch-first, one-directional
    ``rnn`` (an ``nn.RNN`` with tanh, ``nn.GRU`` or ``nn.LSTM``; its parameters under
    ``prefix``) of every member from inputs ``x`` ``(K, B, T, I)`` and initial ``state``:
    ``(h_0,)``, for the LSTM ``(h_0, c_0)``, each ``(K, layers, B, H)``."""
    if not rnn.batch_first or rnn.bidirectional or rnn.proj_size or not rnn.bias:
        raise ValueError("only batch-first, one-directional RNNs with biases are stacked")
    if rnn.mode == "LSTM":
        return _lstm(rnn, parameters, prefix, x, state)
    function = {"RNN_TANH": StackedElman, "GRU": StackedGRU}.get(rnn.mode)
    if function is None:
        raise ValueError(f"cannot stack a {rnn.mode} recurrence")
    for layer in range(rnn.num_layers):
        weights = [parameters[_name(prefix, f"{name}_l{layer}")] for name in _WEIGHTS]
        x = function.apply(x, state[0][:, layer], *weights)
    return x


#: The parameters of one layer of a torch RNN, in the order its kernels take them.
_WEIGHTS = ("weight_ih", "weight_hh", "bias_ih", "bias_hh")


def _lstm(
    rnn: nn.LSTM, parameters: Parameters, prefix: str, x: Tensor, state: tuple[Tensor, ...]
) -> Tensor:
    """The LSTM of every member through torch's own kernel, one call per member on views of
    the stacked weights (bit for bit the member's ``nn.LSTM``)."""
    names = [_name(prefix, f"{name}_l{layer}") for layer in range(rnn.num_layers)
             for name in _WEIGHTS]  # fmt: skip
    weights = zip(*(parameters[name].unbind(0) for name in names), strict=True)
    outputs = [
        torch.lstm(inputs, (h0, c0), list(member), True, rnn.num_layers, 0.0, True, False,
                   True)[0]
        for inputs, h0, c0, member in zip(x.unbind(0), state[0].unbind(0), state[1].unbind(0),
                                          weights, strict=True)
    ]  # fmt: skip
    return torch.stack(outputs)


def _time_major_inputs(x: Tensor, weight_ih: Tensor, bias: Tensor) -> tuple[Tensor, Tensor]:
    """``x`` ``(K, B, T, I)`` as ``(K, T B, I)`` (time-major within a member) and its input
    projection ``x W_ih^T + b`` as ``(T, K, B, G)``, one product for all steps."""
    n_members, batch, steps, features = x.shape
    flat = x.transpose(1, 2).reshape(n_members, steps * batch, features)
    projected = torch.baddbmm(bias.unsqueeze(1), flat, weight_ih.transpose(1, 2))
    return flat, projected.reshape(n_members, steps, batch, -1).transpose(0, 1).contiguous()


def _weight_gradients(
    flat_inputs: Tensor, previous: Tensor, weight_ih: Tensor, d_input: Tensor, d_hidden: Tensor
) -> tuple[Tensor, ...]:
    """The gradients of an input ``(K, T B, I)`` and of ``W_ih``, ``W_hh``, ``b_ih``, ``b_hh``
    from the gradients of the pre-activations ``d_input`` (of ``x W_ih^T + b_ih``) and
    ``d_hidden`` (of ``h W_hh^T + b_hh``), ``(T, K, B, G)``, and the previous states
    ``previous`` ``(T, K, B, H)``: one product each over all steps."""
    n_members = flat_inputs.shape[0]

    def flat(grad: Tensor) -> Tensor:  # (T, K, B, G) -> (K, T B, G)
        return grad.transpose(0, 1).reshape(n_members, -1, grad.shape[-1])

    d_input, d_hidden, previous = flat(d_input), flat(d_hidden), flat(previous)
    d_weight_ih = torch.bmm(d_input.transpose(1, 2), flat_inputs)
    d_weight_hh = torch.bmm(d_hidden.transpose(1, 2), previous)
    return torch.bmm(d_input, weight_ih), d_weight_ih, d_weight_hh, d_input.sum(1), d_hidden.sum(1)


def _batch_first(flat: Tensor, batch: int) -> Tensor:
    """``(K, T B, F)`` (time-major) as ``(K, B, T, F)``."""
    return flat.reshape(flat.shape[0], -1, batch, flat.shape[-1]).transpose(1, 2)


class StackedElman(torch.autograd.Function):
    """One layer of the Elman RNN of every member (thesis eq. 2.3, ``nn.RNN`` with tanh):
    ``h_t = tanh(x_t W_ih^T + b_ih + h_{t-1} W_hh^T + b_hh)``; ``apply(x (K, B, T, I),
    h_0 (K, B, H), W_ih (K, H, I), W_hh (K, H, H), b_ih (K, H), b_hh (K, H))`` returns the
    states ``(K, B, T, H)``."""

    @staticmethod
    def forward(ctx: FunctionCtx, x: Tensor, h0: Tensor, weight_ih: Tensor, weight_hh: Tensor,
                bias_ih: Tensor, bias_hh: Tensor) -> Tensor:  # fmt: skip
        flat, states = _time_major_inputs(x, weight_ih, bias_ih + bias_hh)
        recurrence = weight_hh.transpose(1, 2).contiguous()
        previous = h0
        for step in states:  # in place: the input projection becomes the state
            previous = step.baddbmm_(previous, recurrence).tanh_()
        ctx.save_for_backward(flat, h0, weight_ih, weight_hh, states)
        return states.permute(1, 2, 0, 3)

    @staticmethod
    def backward(ctx: FunctionCtx, d_out: Tensor) -> tuple[Tensor | None, ...]:
        flat, h0, weight_ih, weight_hh, states = ctx.saved_tensors
        d_out = d_out.permute(2, 0, 1, 3)
        derivative = 1.0 - states * states
        d_pre = torch.empty_like(states)
        d_h = torch.zeros_like(h0)
        for t in range(len(states) - 1, -1, -1):
            torch.mul(d_h.add_(d_out[t]), derivative[t], out=d_pre[t])
            d_h = torch.bmm(d_pre[t], weight_hh)
        previous = torch.cat([h0.unsqueeze(0), states[:-1]])
        d_x, d_wih, d_whh, d_bias, _ = _weight_gradients(flat, previous, weight_ih, d_pre, d_pre)
        return _batch_first(d_x, h0.shape[1]), d_h, d_wih, d_whh, d_bias, d_bias


class StackedGRU(torch.autograd.Function):
    """One layer of the GRU of every member, in ``nn.GRU``'s form: ``r, z = sigmoid(x W_i^T
    + b_i + h W_h^T + b_h)`` (their rows), ``n = tanh(x W_in^T + b_in + r (h W_hn^T +
    b_hn))``, ``h' = (1 - z) n + z h``; arguments as :class:`StackedElman`'s with ``3 H``
    rows of weights (r, z, n)."""

    @staticmethod
    def forward(ctx: FunctionCtx, x: Tensor, h0: Tensor, weight_ih: Tensor, weight_hh: Tensor,
                bias_ih: Tensor, bias_hh: Tensor) -> Tensor:  # fmt: skip
        hidden = h0.shape[-1]
        flat, gates = _time_major_inputs(x, weight_ih, bias_ih)
        recurrence, bias = weight_hh.transpose(1, 2).contiguous(), bias_hh.unsqueeze(1)
        states = x.new_empty(len(gates) + 1, *h0.shape)
        states[0] = h0
        hidden_new = x.new_empty(len(gates), *h0.shape)  # h W_hn^T + b_hn of every step
        for t, gate in enumerate(gates):  # in place: the gates become r, z and n
            from_state = torch.baddbmm(bias, states[t], recurrence)
            gate[..., : 2 * hidden].add_(from_state[..., : 2 * hidden]).sigmoid_()
            hidden_new[t] = from_state[..., 2 * hidden :]
            new = gate[..., 2 * hidden :].addcmul_(gate[..., :hidden], hidden_new[t]).tanh_()
            torch.addcmul(new, gate[..., hidden : 2 * hidden], states[t] - new, out=states[t + 1])
        ctx.save_for_backward(flat, weight_ih, weight_hh, states, gates, hidden_new)
        return states[1:].permute(1, 2, 0, 3)

    @staticmethod
    def backward(ctx: FunctionCtx, d_out: Tensor) -> tuple[Tensor | None, ...]:
        flat, weight_ih, weight_hh, states, gates, hidden_new = ctx.saved_tensors
        hidden = states.shape[-1]
        d_out = d_out.permute(2, 0, 1, 3)
        reset, update, new = gates.split(hidden, dim=-1)
        previous = states[:-1]
        # d h' -> d of the pre-activations of n and z, d n_pre -> d of r's, for all steps
        to_new = (1.0 - update) * (1.0 - new * new)
        to_update = (previous - new) * update * (1.0 - update)
        to_reset = hidden_new * reset * (1.0 - reset)
        d_input = torch.empty_like(gates)
        d_hidden = torch.empty_like(gates)
        d_h = torch.zeros_like(states[0])
        for t in range(len(gates) - 1, -1, -1):
            d_h = d_h + d_out[t]
            d_new = torch.mul(d_h, to_new[t], out=d_input[t, ..., 2 * hidden :])
            torch.mul(d_new, to_reset[t], out=d_input[t, ..., :hidden])
            torch.mul(d_h, to_update[t], out=d_input[t, ..., hidden : 2 * hidden])
            d_hidden[t, ..., : 2 * hidden] = d_input[t, ..., : 2 * hidden]
            torch.mul(d_new, reset[t], out=d_hidden[t, ..., 2 * hidden :])
            d_h = torch.baddbmm(d_h * update[t], d_hidden[t], weight_hh)
        d_x, d_wih, d_whh, d_bih, d_bhh = _weight_gradients(flat, previous, weight_ih, d_input,
                                                            d_hidden)  # fmt: skip
        return _batch_first(d_x, states.shape[2]), d_h, d_wih, d_whh, d_bih, d_bhh
