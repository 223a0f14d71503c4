"""GRU and LSTM peers on Ring's sequence benchmarks, beside `tth sequences` in the same run.

The data are the engine's own: `tth.sequence_data` hands out, for a seed, exactly the strings
`tth sequences TASK --seed SEED` presents (drawn by the same Rust code from the same random
streams), and the peers are judged by the project's criterion (the k most active outputs are
exactly the k legal successors, a tie at the boundary wrong).

Tasks and protocols (the project's, see `adapters/sequences/src/`):

- ``reber``: Ring's continuous stream, never reset. Every prediction of a string is judged as
  it is made, before the string is learned from; training stops after 100 strings in a row
  entirely right (the streak counted), then 128 fresh strings continue the stream with
  learning off. ``--reading ring-stated`` (Ring's stated task: the target is one-hot on the
  symbol that came) or ``--reading legal-set`` (targets 1 on every legal successor: a
  different, easier task, since which symbols are legal is the grammar's hidden state).
- ``embedded-reber``: Hochreiter and Schmidhuber's protocol: 256 training and 256 test strings,
  reset before each, the training set shuffled each pass; after each pass the frozen network
  predicts both sets, and the run is solved when every judged prediction of both is right.
  Strings presented are counted.
- ``gap``: Mozer's variable-gap task of ``--gap N``: the two sequences, reset before each,
  epochs counted until both are predicted entirely.

The peers (``--peers``, names ``CELL-LOSS``): a one-layer GRU or LSTM (``--hidden``, 32 units
by default) and a linear read-out, trained by Adam (``--lr``, 0.01) with back-propagation
through each string (one update per string, at its end; in the stream the state is carried
into the next string, detached). Losses: ``bce`` (a sigmoid per output, binary cross-entropy:
the per-output loss), ``mse`` (a sigmoid per output, squared error), ``ce`` (a softmax over the
outputs, cross-entropy; on multi-hot targets the target is spread evenly over the legal set).
Weights drawn by ``torch.manual_seed(seed)``; the embedded passes ordered by numpy's PCG64 of
the seed. None of these constants was tuned on any seed reported.

One command per table, for example (seeds 1-10, one thread, low priority):

    nice -n 10 python examples/python/peers/sequences.py reber --reading ring-stated --runs 10
    nice -n 10 python examples/python/peers/sequences.py reber --reading legal-set --runs 10
    nice -n 10 python examples/python/peers/sequences.py embedded-reber --runs 5
    nice -n 10 python examples/python/peers/sequences.py gap --gap 10 --runs 5
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

import tth

from common import fmt, mean, median, one_thread, provenance, run_tth_json, seeds_of

LOSSES = ("bce", "mse", "ce")
CELLS = {"gru": nn.GRU, "lstm": nn.LSTM}
# The engine's budgets (src/cmd/sequences.rs): Reber strings, embedded passes, gap epochs.
TTH_BUDGETS = {"reber": 20_000, "embedded-reber": 200, "gap": 1_000}
# Strings each protocol tests on: Ring's 128 fresh ones, the embedded grammar's 256, the gap
# task's two sequences.
TEST_STRINGS = {"reber": 128, "embedded-reber": 256, "gap": 2}
DEFAULT_PEERS = {
    ("reber", "ring-stated"): ["gru-bce", "gru-ce", "lstm-bce", "lstm-ce"],
    ("reber", "legal-set"): ["gru-bce", "lstm-bce"],
    ("embedded-reber", None): ["lstm-ce", "gru-ce"],
    ("gap", None): ["lstm-ce", "gru-ce"],
}


class Peer(nn.Module):
    """A one-layer recurrent network with a linear read-out, over one-hot symbols."""

    def __init__(self, cell: str, alphabet: int, hidden: int):
        super().__init__()
        self.rnn = CELLS[cell](alphabet, hidden, batch_first=True)
        self.out = nn.Linear(hidden, alphabet)
        self.alphabet = alphabet

    def forward(self, symbols: torch.Tensor, state=None):
        """Scores for the successor of each symbol of a batch of index sequences (B, T)."""
        x = nn.functional.one_hot(symbols, self.alphabet).float()
        y, state = self.rnn(x, state)
        return self.out(y), state


def detach(state):
    if state is None:
        return None
    if isinstance(state, tuple):
        return tuple(s.detach() for s in state)
    return state.detach()


def judge(scores: np.ndarray, legal: list[int]) -> bool:
    """The project's top-k criterion (`predicts_exactly`): the k largest scores are exactly the
    k legal successors, a tie at the boundary wrong; an empty set judges nothing."""
    k = len(legal)
    if k == 0 or k >= len(scores):
        return True
    inside = np.zeros(len(scores), dtype=bool)
    inside[legal] = True
    return bool(scores[inside].min() > scores[~inside].max())


def all_right(scores: np.ndarray, seq: dict) -> bool:
    return all(judge(scores[k], seq["legal"][k]) for k in range(len(seq["symbols"])))


def targets(seq: dict, alphabet: int, legal_set: bool) -> tuple[torch.Tensor, torch.Tensor]:
    """(multi-hot or one-hot target rows, mask of the steps that learn) for one sequence."""
    n = len(seq["symbols"])
    t = torch.zeros(n, alphabet)
    learns = torch.zeros(n, dtype=torch.bool)
    for k, nxt in enumerate(seq["next"]):
        if nxt is None:
            continue
        learns[k] = True
        if legal_set and seq["legal"][k]:
            t[k, seq["legal"][k]] = 1.0
        else:
            t[k, nxt] = 1.0
    return t, learns


def loss_of(scores: torch.Tensor, target: torch.Tensor, learns: torch.Tensor, loss: str):
    s, t = scores[learns], target[learns]
    if loss == "bce":
        return nn.functional.binary_cross_entropy_with_logits(s, t, reduction="sum") / len(s)
    if loss == "mse":
        return ((torch.sigmoid(s) - t) ** 2).sum() / len(s)
    share = t / t.sum(dim=1, keepdim=True)
    return -(share * torch.log_softmax(s, dim=1)).sum() / len(s)


@dataclass
class PeerRun:
    seed: int
    solved: bool
    presentations: int
    test_correct: int
    test_total: int
    seconds: float


class Learner:
    """A peer with its optimiser, learning one sequence at a time."""

    def __init__(self, name: str, alphabet: int, hidden: int, lr: float, seed: int):
        cell, loss = name.split("-")
        torch.manual_seed(seed)
        self.net = Peer(cell, alphabet, hidden)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=lr)
        self.loss = loss
        self.alphabet = alphabet

    def present(self, seq: dict, state, learn: bool, legal_set: bool):
        """Scores of one sequence from `state` (judged before learning), and the next state."""
        symbols = torch.tensor([seq["symbols"]])
        if not learn:
            with torch.no_grad():
                scores, state = self.net(symbols, state)
            return scores[0].numpy(), state
        scores, new_state = self.net(symbols, state)
        t, learns = targets(seq, self.alphabet, legal_set)
        if learns.any():
            self.opt.zero_grad()
            loss_of(scores[0], t, learns, self.loss).backward()
            self.opt.step()
        out = scores[0].detach().numpy()
        if not np.isfinite(out).all():
            raise FloatingPointError("the peer's outputs are not finite (diverged)")
        return out, detach(new_state)

    def frozen_accuracy(self, seqs: list[dict]) -> float:
        """Fraction of `seqs` predicted entirely, each from reset, in one padded batch (the
        networks are causal, so padding after a sequence changes none of its outputs)."""
        longest = max(len(s["symbols"]) for s in seqs)
        batch = torch.zeros(len(seqs), longest, dtype=torch.long)
        for i, s in enumerate(seqs):
            batch[i, : len(s["symbols"])] = torch.tensor(s["symbols"])
        with torch.no_grad():
            scores, _ = self.net(batch)
        scores = scores.numpy()
        right = sum(all_right(scores[i, : len(s["symbols"])], s) for i, s in enumerate(seqs))
        return right / len(seqs)


def reber_peer(name, seed, args, legal_set) -> PeerRun:
    """Ring's stream protocol, as `adapters/sequences/src/stream.rs` runs it."""
    data = tth.sequence_data("reber", seed=seed, strings=args.budget, test_strings=128)
    learner = Learner(name, len(data["alphabet"]), args.hidden, args.lr, seed)
    start = time.perf_counter()
    state, strings, in_a_row = None, 0, 0
    while in_a_row < 100 and strings < args.budget:
        seq = data["train"][strings]
        scores, state = learner.present(seq, state, True, legal_set)
        strings += 1
        in_a_row = in_a_row + 1 if all_right(scores, seq) else 0
    solved = in_a_row >= 100
    test_correct = 0
    for seq in data["test"]:
        scores, state = learner.present(seq, state, False, legal_set)
        test_correct += all_right(scores, seq)
    return PeerRun(seed, solved, strings, test_correct, 128, time.perf_counter() - start)


def epoch_peer(name, seed, args, task) -> PeerRun:
    """The epoch protocol, as `adapters/sequences/src/epochs.rs` runs it."""
    data = tth.sequence_data(task, seed=seed, gap=args.gap)
    learner = Learner(name, len(data["alphabet"]), args.hidden, args.lr, seed)
    order = np.random.Generator(np.random.PCG64(seed))
    train, test = data["train"], data["test"]
    start = time.perf_counter()
    presentations, epochs, solved = 0, 0, False
    test_accuracy = 0.0
    while epochs < args.budget:
        indices = order.permutation(len(train)) if task == "embedded-reber" else range(len(train))
        for i in indices:
            learner.present(train[int(i)], None, True, False)
            presentations += task == "embedded-reber"
        epochs += 1
        presentations += task == "gap"
        test_accuracy = learner.frozen_accuracy(test)
        if learner.frozen_accuracy(train) == 1.0 and test_accuracy == 1.0:
            solved = True
            break
    right = round(test_accuracy * len(test))
    return PeerRun(seed, solved, presentations, right, len(test), time.perf_counter() - start)


def tth_args(args) -> list[str]:
    out = ["sequences", args.task, "--seed", str(args.seed), "--runs", str(args.runs)]
    out += ["--no-baseline"]
    if args.task == "reber":
        out += ["--reading", args.reading]
        if args.tth_output:
            out += ["--output", args.tth_output]
    if args.task == "gap":
        out += ["--gap", str(args.gap)]
    return out


def row(model: str, runs: list[dict], hidden: int) -> str:
    units = (fmt(mean([r["units"] for r in runs])) + " grown") if "units" in runs[0] else f"{hidden} fixed"
    solved = [r["presentations"] for r in runs if r["solved"]]
    full = sum(1 for r in runs if r["solved"] and r["test_correct"] == r["test_total"])
    sd = float(np.std(solved, ddof=1)) if len(solved) > 1 else None
    return (
        f"| {model} | {len(solved)} of {len(runs)} | {fmt(mean(solved))} | {fmt(sd)} | "
        f"{fmt(median(solved), 0)} | {min(solved) if solved else '-'} | {full} of {len(runs)} | "
        f"{units} | {fmt(mean([r['seconds'] for r in runs]), 2)} |"
    )


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("task", choices=["reber", "embedded-reber", "gap"])
    p.add_argument("--reading", choices=["ring-stated", "legal-set"], default="ring-stated")
    p.add_argument(
        "--tth-output",
        choices=["linear", "softmax", "softmax-surprise"],
        help="tth's output layer on the Reber grammar (as tth --output; tth's default if not given)",
    )
    p.add_argument("--gap", type=int, help="symbols between the triggers (gap task)")
    p.add_argument("--seed", type=int, default=1, help="first seed (as tth --seed)")
    p.add_argument("--runs", type=int, default=5, help="seeds seed, seed+1, ...")
    p.add_argument("--peers", nargs="+", help="CELL-LOSS names, e.g. gru-ce lstm-bce")
    p.add_argument("--hidden", type=int, default=32)
    p.add_argument("--lr", type=float, default=0.01)
    p.add_argument("--budget", type=int, help="strings (reber), passes or epochs; tth's default")
    p.add_argument("--no-tth", action="store_true", help="run the peers alone")
    p.add_argument("--json", help="write every run's record here")
    args = p.parse_args(argv)
    if args.task == "gap" and args.gap is None:
        p.error("the gap task needs --gap N")
    if args.task != "gap" and args.gap is not None:
        p.error("--gap is for the gap task")
    if args.task != "reber" and args.tth_output is not None:
        p.error("--tth-output is for the Reber grammar")
    key = (args.task, args.reading if args.task == "reber" else None)
    peers = args.peers or DEFAULT_PEERS[key]
    for name in peers:
        cell, _, loss = name.partition("-")
        if cell not in CELLS or loss not in LOSSES:
            p.error(f"--peers: {name!r} is not CELL-LOSS with CELL in gru, lstm, LOSS in bce, mse, ce")
    args.budget = args.budget or TTH_BUDGETS[args.task]
    one_thread()
    seeds = seeds_of(args.seed, args.runs)

    report = {"provenance": provenance(), "task": args.task, "seeds": seeds, "models": {}}
    if args.task == "reber":
        report["reading"] = args.reading
    if args.task == "gap":
        report["gap"] = args.gap
    if not args.no_tth:
        t = run_tth_json(tth_args(args))
        report["models"]["tth"] = [
            {
                "seed": r["seed"],
                "solved": r["solved"],
                "presentations": r["presentations"],
                "test_correct": round(r["test_accuracy"] * TEST_STRINGS[args.task]),
                "test_total": TEST_STRINGS[args.task],
                "seconds": r["seconds"],
                "units": r["high_level_units"],
                "height": r["max_height"],
            }
            for r in t["runs"]
        ]
        report["tth_parameters"] = t.get("parameters")
    for name in peers:
        runs = []
        for seed in seeds:
            if args.task == "reber":
                run = reber_peer(name, seed, args, args.reading == "legal-set")
            else:
                run = epoch_peer(name, seed, args, args.task)
            print(f"{name} seed {seed}: {asdict(run)}", file=sys.stderr, flush=True)
            runs.append(asdict(run))
        report["models"][f"{name.split('-')[0].upper()}-{args.hidden} {name.split('-')[1]}"] = runs

    unit = {"reber": "strings", "embedded-reber": "strings", "gap": "epochs"}[args.task]
    what = args.task + (f" ({args.reading})" if args.task == "reber" else "")
    what += f" gap {args.gap}" if args.task == "gap" else ""
    budget_unit = {"reber": "strings", "embedded-reber": "passes", "gap": "epochs"}[args.task]
    print(f"\n{what}, seeds {seeds[0]}-{seeds[-1]}, {unit} to criterion (budget {args.budget:,}"
          f" {budget_unit}), torch {torch.__version__}, one thread\n")
    print(f"| model | solved | mean {unit} | sd | median | best | all test strings right | units | mean seconds |")
    print("|---|---|---|---|---|---|---|---|---|")
    for model, runs in report["models"].items():
        print(row(model, runs, args.hidden))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
