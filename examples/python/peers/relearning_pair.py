"""The generated pair of the relearning comparison, chosen by a rule fixed before any learner
ran on it: Fig. 5 after Fig. 1 needs no new learning (the Fig. 1 network already takes Fig. 5's
goal), so the side-by-side comparison of relearning needs a pair whose change does.

The rule: family seed 1, the wall moved; event counts from 4 upwards, and for each the
generator's kinds in its order (corners, tjunction, crossing, side-lamps, goal-lamp, mixed);
the first pair that

1. one network that sees the events can solve (``tth maze check ORIGINAL CHANGED``: solvable,
   no aliased pair), and
2. whose changed demonstration takes at some sensation an action the original's demonstration
   never takes at that sensation (a new pairing of event and action: a network that learned
   only the original has never been taught it, so the change needs relearning; Fig. 5 has
   none, every one of its event-action pairs is one of Fig. 1's).

    python examples/python/peers/relearning_pair.py            # prints the walk and the pair
    python examples/python/peers/relearning_pair.py --out DIR  # and writes the two maze files

The pair is the plan ``plans/peers_relearning.toml`` (its ``[[generated]]`` table);
``from_scratch.py --plan plans/peers_relearning.toml`` runs it side by side.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from common import tth_binary

KINDS = ["corners", "tjunction", "crossing", "side-lamps", "goal-lamp", "mixed"]
SEED = 1
CHANGE = "wall"


def generate(kind: str, events: int, seed: int, change: str | None, out: Path) -> bool:
    """`tth maze generate` into `out`; False when the generator finds no layout."""
    command = [tth_binary(), "maze", "generate", "--kind", kind, "--events", str(events),
               "--seed", str(seed), "--out", str(out)]
    if change:
        command += ["--changed", change]
    return subprocess.run(command, capture_output=True, text=True).returncode == 0


def check(files: list[Path]) -> dict:
    """`tth maze check --json` of the files: their events and whether one network solves all."""
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "check.json"
        subprocess.run([tth_binary(), "maze", "check", *map(str, files), "--json", str(out)],
                       check=True, capture_output=True)
        return json.loads(out.read_text())


def new_pairings(original: list[dict], changed: list[dict]) -> list[tuple[str, str]]:
    """The changed demonstration's (sensation, action) pairs the original's never has."""
    seen = {(e["sensation"], e["action"]) for e in original}
    return sorted({(e["sensation"], e["action"]) for e in changed} - seen)


def pick(max_events: int, keep: Path | None) -> dict | None:
    """Walks the rule's order and returns the first pair that meets it (printing each tried)."""
    with tempfile.TemporaryDirectory() as scratch:
        where = keep or Path(scratch)
        for events in range(4, max_events + 1):
            for kind in KINDS:
                a, b = where / "original.maze", where / "changed.maze"
                if not (generate(kind, events, SEED, None, a) and generate(kind, events, SEED, CHANGE, b)):
                    print(f"{kind} {events} events: no layout", file=sys.stderr)
                    continue
                facts = check([a, b])
                new = new_pairings(facts["mazes"][0]["events"], facts["mazes"][1]["events"])
                ok = facts["aliasing"]["solvable"] and bool(new)
                print(f"{kind} {events} events: solvable {facts['aliasing']['solvable']}, new "
                      f"pairings {new or 'none'}{' <- the pair' if ok else ''}", file=sys.stderr)
                if ok:
                    names = [m["name"] for m in facts["mazes"]]
                    if keep:
                        for path, name in zip((a, b), names):
                            path.rename(keep / f"{name}.maze")
                    return {"kind": kind, "events": events, "seed": SEED, "change": CHANGE,
                            "names": names, "new_pairings": new}
    return None


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--max-events", type=int, default=16)
    p.add_argument("--out", type=Path, metavar="DIR", help="write the pair's two maze files here")
    args = p.parse_args(argv)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
    found = pick(args.max_events, args.out)
    if found is None:
        print(f"no pair up to {args.max_events} events meets the rule", file=sys.stderr)
        return 1
    print(json.dumps(found))
    return 0


if __name__ == "__main__":
    sys.exit(main())
