"""The acting half of a recurrent Q-network in numpy: one step of PyTorch's GRU or LSTM (the
same equations, gate order and weights), because at batch 1 a PyTorch call costs far more than
its arithmetic, and acting (every environment step, every greedy check) is most of a run.
Learning stays in PyTorch; the weights are copied here after every update."""

from __future__ import annotations

import numpy as np
from torch import nn


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


class FastCell:
    """One-step numpy copy of a one-layer `nn.GRU` or `nn.LSTM` and its linear read-out."""

    def __init__(self, rnn: nn.Module, out: nn.Linear):
        g = lambda t: t.detach().numpy().astype(np.float64)  # noqa: E731
        self.lstm = isinstance(rnn, nn.LSTM)
        self.w_ih, self.w_hh = g(rnn.weight_ih_l0), g(rnn.weight_hh_l0)
        self.b_ih, self.b_hh = g(rnn.bias_ih_l0), g(rnn.bias_hh_l0)
        # The LSTM adds both biases to every gate: added once here rather than at every step.
        self.bias = self.b_ih + self.b_hh
        self.w_out, self.b_out = g(out.weight), g(out.bias)
        self.hidden = rnn.hidden_size

    def initial(self):
        h = np.zeros(self.hidden)
        return (h, np.zeros(self.hidden)) if self.lstm else h

    def step(self, x: np.ndarray, state):
        """(outputs, next state) for one input row from `state`."""
        n = self.hidden
        if self.lstm:
            h, c = state
            z = self.w_ih @ x
            z += self.w_hh @ h
            z += self.bias
            # One sigmoid over all four gates (the candidate's quarter unused): at this size a
            # numpy call costs more than its arithmetic.
            s = _sigmoid(z)
            c = s[n : 2 * n] * c + s[:n] * np.tanh(z[2 * n : 3 * n])
            h = s[3 * n :] * np.tanh(c)
            return self.w_out @ h + self.b_out, (h, c)
        h = state
        gi = self.w_ih @ x + self.b_ih
        gh = self.w_hh @ h + self.b_hh
        r = _sigmoid(gi[:n] + gh[:n])
        u = _sigmoid(gi[n : 2 * n] + gh[n : 2 * n])
        cand = np.tanh(gi[2 * n :] + r * gh[2 * n :])
        h = (1.0 - u) * cand + u * h
        return self.w_out @ h + self.b_out, h
