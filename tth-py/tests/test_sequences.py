"""`tth.sequence_data`: the strings of `tth sequences` for learners written in Python (the
PyTorch peers of examples/python/peers/). That they are the very strings a run presents is
asserted on the Rust side (adapters' benchmark tests); here, their shape and their refusals."""

import pytest

import tth

SYMBOLS = ["B", "T", "S", "X", "V", "P", "E"]


def test_reber_stream_strings_are_labelled_grammar_strings():
    data = tth.sequence_data("reber", seed=3, strings=200, test_strings=128)
    assert data["alphabet"] == SYMBOLS
    assert (len(data["train"]), len(data["test"])) == (200, 128)
    total = 0
    for seq in data["train"] + data["test"]:
        s, nxt, legal = seq["symbols"], seq["next"], seq["legal"]
        assert (s[0], s[-1]) == (0, 6)
        assert len(s) == len(nxt) == len(legal)
        # The stream: every step learns towards the symbol that came, the last towards B.
        assert nxt == s[1:] + [0]
        assert all(n in ok for n, ok in zip(nxt, legal))
        assert all(len(ok) in (1, 2) for ok in legal)
        total += len(s)
    assert 7.5 < total / 328 < 8.5, "a Reber string's mean length is 8"


def test_the_same_seed_gives_the_same_stream_and_its_prefix():
    a = tth.sequence_data("reber", seed=5, strings=40)
    b = tth.sequence_data("reber", seed=5, strings=10, test_strings=5)
    assert b["train"] == a["train"][:10]
    assert b["test"] == a["test"][:5]
    assert tth.sequence_data("reber", seed=6, strings=10)["train"] != b["train"]


def test_embedded_reber_and_gap_sets():
    data = tth.sequence_data("embedded-reber", seed=2)
    assert (len(data["train"]), len(data["test"])) == (256, 256)
    for seq in data["train"]:
        s = seq["symbols"]
        assert s[1] == s[-2] and s[1] in (1, 5)
        assert seq["next"][-1] is None and seq["legal"][-1] == []
    gap = tth.sequence_data("gap", gap=10)
    assert len(gap["alphabet"]) == 13
    x, y = gap["train"]
    assert (x["symbols"][0], x["symbols"][11], y["symbols"][0], y["symbols"][11]) == (0, 0, 1, 1)
    assert gap["test"] == gap["train"]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"task": "reber", "strings": 10**9}, "at most"),
        ({"task": "gap"}, "needs gap"),
        ({"task": "gap", "gap": 0}, "outside"),
        ({"task": "reber", "gap": 3}, "gap task"),
        ({"task": "tiger"}, "unknown task"),
    ],
)
def test_bad_requests_are_refused_with_a_message(kwargs, message):
    with pytest.raises(tth.ConfigError, match=message):
        tth.sequence_data(**kwargs)
