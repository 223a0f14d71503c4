"""Checks of the peers' own pieces (run with torch installed, not part of the project's tests):
`python -m pytest examples/python/peers`."""

import numpy as np
import pytest
import torch
from torch import nn

from fastcell import FastCell
from sequences import judge, loss_of, targets


@pytest.mark.parametrize("cell", [nn.GRU, nn.LSTM])
def test_the_numpy_step_is_torch_s_step(cell):
    torch.manual_seed(3)
    rnn, out = cell(6, 16, batch_first=True), nn.Linear(16, 4)
    x = torch.randn(1, 12, 6)
    with torch.no_grad():
        y, _ = rnn(x)
        want = out(y)[0].numpy()
    fast, state = FastCell(rnn, out), None
    state = fast.initial()
    for t in range(12):
        q, state = fast.step(x[0, t].numpy().astype(np.float64), state)
        np.testing.assert_allclose(q, want[t], atol=1e-5)


def test_the_criterion_is_the_project_s_top_k_with_ties_wrong():
    assert judge(np.array([0.1, 0.5, 0.2, 0.4]), [1, 3])
    assert not judge(np.array([0.1, 0.5, 0.45, 0.4]), [1, 3])
    assert not judge(np.array([0.4, 0.5, 0.2, 0.4]), [1, 3]), "a tie is wrong"
    assert judge(np.array([0.0, 1.0, 0.0]), [1])
    assert not judge(np.array([0.0, 1.0, 0.0]), [2])
    assert judge(np.array([0.3, 0.1]), [])


def test_targets_and_losses():
    seq = {"symbols": [0, 1, 2], "next": [1, 2, None], "legal": [[1, 5], [2], []]}
    t, learns = targets(seq, 7, legal_set=False)
    assert learns.tolist() == [True, True, False]
    assert t[0].tolist() == [0, 1, 0, 0, 0, 0, 0]
    t, _ = targets(seq, 7, legal_set=True)
    assert t[0].tolist() == [0, 1, 0, 0, 0, 1, 0]
    # Cross-entropy on a one-hot target is -log softmax of the symbol that came.
    scores = torch.zeros(3, 7)
    t, learns = targets(seq, 7, legal_set=False)
    assert loss_of(scores, t, learns, "ce").item() == pytest.approx(np.log(7))
    assert loss_of(scores, t, learns, "mse").item() == pytest.approx(0.25 * 6 + 0.25)
