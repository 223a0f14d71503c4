"""From scratch under the paper's trial rule, side by side in one run: Fig. 1, then Fig. 5 after
Fig. 1, for tth's four trial learners and the GRU-16 and LSTM-16 recurrent Q-network peers, on
the same seeds; one table of trials and environment steps for every learner and both phases.

    nice -n 10 python examples/python/peers/from_scratch.py --seeds 1-20 --json from_scratch.json

- tth's learners (``continual``, ``continual-robust``, ``q``, ``q-replay``, each from a zero
  network, no imitation, no bootstrapping) run through ``tth sweep`` with the shipped plan
  ``plans/peers_side_by_side.toml`` (its copy with these seeds, the budget and the rule).
- The peers (``drqn.py``'s recurrent Q-network: GRU or LSTM of 16 units, whole-episode replay,
  epsilon-greedy at 0.1) run on ``tth.gym.PathTask-v0`` with ``trial_rule="paper"`` over the
  same maze files, with the same budgets per trial and the same budget of trials per phase.
- A phase is solved when the greedy policy, checked before the first trial and after every one
  (learning nothing, not counted), earns the reward. Fig. 5 counts only after a solved Fig. 1.
  Environment steps are the decisions of the learning trials.

The peers cost minutes a run and tth's four learners seconds for all seeds, so the two halves
can be run apart and joined: ``--no-peers`` runs tth alone (a few minutes for ``--seeds 1-20``
on a shared 2-core machine), ``--peers-from FILE`` takes the peers' runs from a report kept by
``--json`` instead of running them again (the peers do not use tth's learners: a change to
those leaves their runs valid), ``--peer-seeds`` runs the peers on fewer seeds than tth, and
``--table FILE...`` prints kept reports' table again (several joined: the peers' seeds can be
split between two commands run at once). A report written part-way (``--json`` is
rewritten after every peer run) is read as what ran.

``--plan FILE`` runs another pair of tasks the same way: a plan like the shipped one with one
``[[files]]`` pair or one ``[[generated]]`` table (one kind, event count, seed and change: the
peers get the same pair from ``tth maze generate``). ``plans/peers_relearning.toml`` is the
generated pair whose change needs relearning (``relearning_pair.py`` says by which rule):

    nice -n 10 python examples/python/peers/from_scratch.py --plan plans/peers_relearning.toml --seeds 1-20 --json relearning.json

The target (issue of the side-by-side comparison): a tth learner solves every seed with a
median of trials at least 10 times below the best peer's; the verdict is printed per phase, on
the seeds every learner shown finished.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import torch

import drqn
from common import fmt, one_thread, provenance
import tth_sweep

PEER_NAMES = {cell: f"{cell.upper()}-16 recurrent Q-network" for cell in drqn.CELLS}


def seed_range(text: str) -> list[int]:
    """``A-B`` (both included) or ``A``: the seeds, as ``tth --seed A --runs B-A+1`` numbers them."""
    try:
        first, dash, last = text.partition("-")
        lo, hi = int(first), int(last if dash else first)
    except ValueError:
        raise argparse.ArgumentTypeError(f"seeds are A-B or A, got {text!r}") from None
    if lo < 0 or hi < lo:
        raise argparse.ArgumentTypeError(f"seeds A-B need 0 <= A <= B, got {text!r}")
    return list(range(lo, hi + 1))


def peer_args(args) -> argparse.Namespace:
    """drqn.py's settings for the side-by-side peers: its defaults, with this run's budget."""
    settings = drqn.parser().parse_args(["side-by-side"])
    settings.trial_rule = "paper"
    settings.max_trials = args.max_trials
    settings.max_steps = 10**12
    settings.hidden = 16
    settings.workers = args.workers
    return settings


def run_peers(args, seeds, report, save, mazes) -> dict[str, list[dict]]:
    """The GRU and LSTM peers on `seeds` (both cells of a seed before the next seed), on the
    two maze files `mazes` in turn."""
    settings = peer_args(args)
    settings.mazes = tuple(str(m) for m in mazes)
    models = {PEER_NAMES[c]: [] for c in args.cells}
    first, second = task_names(report)
    for cell, run in drqn.peer_runs(settings, seeds, args.cells):
        models[PEER_NAMES[cell]].append(run)
        print(f"{cell} seed {run['seed']}: {first} {run['fig1']['trials']} trials "
              f"({run['fig1']['steps']} steps), {second} {run['fig5']['trials']} trials "
              f"({run['fig5']['steps']} steps), {run['seconds']:.0f} s", file=sys.stderr, flush=True)
        save({**report, "models": {**report["models"], **models}, "complete": False})
    return models


def seed_text(seeds: list[int]) -> str:
    """Seeds as ranges: ``1-13, 15-16``."""
    parts, start = [], None
    for i, s in enumerate(seeds):
        if start is None:
            start = s
        if i + 1 == len(seeds) or seeds[i + 1] != s + 1:
            parts.append(str(s) if s == start else f"{start}-{s}")
            start = None
    return ", ".join(parts)


def common_seeds(models: dict[str, list[dict]]) -> list[int]:
    """The seeds every learner finished."""
    finished = [{r["seed"] for r in runs} for runs in models.values() if runs]
    if not finished:
        sys.exit("error: no learner finished a seed")
    common = sorted(set.intersection(*finished))
    if not common:
        sys.exit("error: no seed was finished by every learner")
    return common


def summaries(models: dict[str, list[dict]], seeds: list[int]) -> dict[str, dict]:
    """Each learner's summary of both phases on `seeds`."""
    out = {}
    for name, runs in models.items():
        on = [r for r in runs if r["seed"] in seeds]
        out[name] = {phase: drqn.phase_summary(on, phase) for phase in drqn.PHASES}
    return out


# The shipped mazes as the paper names them (a report written before reports named their
# tasks ran these).
FIGURES = {"fig1": "Fig. 1", "fig5": "Fig. 5"}


def task_names(report: dict) -> tuple[str, str]:
    """The two tasks' names."""
    first, second = (FIGURES.get(t, t) for t in report.get("tasks") or ("fig1", "fig5"))
    return first, second


def maze_name(path: Path) -> str:
    """The `name = ...` of a maze file's header."""
    for line in path.read_text().splitlines():
        if line.startswith(";"):
            continue
        key, _, value = line.partition("=")
        if key.strip() == "name":
            return value.strip()
    sys.exit(f"error: {path}: no name in its header")


def titles(report: dict) -> dict[str, str]:
    """Each phase's title: the first task from scratch, the second after it."""
    first, second = task_names(report)
    return {"fig1": f"{first} from scratch", "fig5": f"{second} after {first} ({second}'s trials)"}


def rows(sums: dict[str, dict], names: tuple[str, str]) -> None:
    first, second = names
    print(f"| learner | {first} solved | median trials | median steps | {second} after {first} "
          "solved | median trials | median steps |")
    print("|---|---|---|---|---|---|---|")
    for name, s in sums.items():
        cells = []
        for phase in drqn.PHASES:
            v = s[phase]
            cells += [f"{v['solved']} of {v['runs']}", drqn.count(v["median_trials"]),
                      drqn.count(v["median_steps"])]
        print(f"| {name} | " + " | ".join(cells) + " |")


def print_table(report: dict) -> dict:
    """The one table (both phases, every learner) on the seeds every learner finished and the
    verdicts on them, then the learners that finished more seeds on all of theirs; returns
    the verdicts."""
    models = report["models"]
    common = common_seeds(models)
    sums = summaries(models, common)
    names = task_names(report)
    print(f"\nFrom scratch under the paper's trial rule: {names[0]}, then {names[1]} after "
          f"{names[0]}. Seeds "
          f"{seed_text(common)} ({len(common)} seeds every learner finished), budget "
          f"{report['max_trials']:,} trials per phase, torch {report['provenance']['torch']}, "
          f"one thread. Medians over the solved runs; steps are the decisions of the learning "
          f"trials.\n")
    rows(sums, names)
    longer = {n: runs for n, runs in models.items() if len(runs) > len(common)}
    if longer:
        seeds = sorted({r["seed"] for runs in longer.values() for r in runs})
        print(f"\nThe learners that finished more seeds, on all of theirs ({seed_text(seeds)}):\n")
        rows(summaries(longer, seeds), names)
    verdicts = {}
    for phase, title in titles(report).items():
        tth_sums = {k: v[phase] for k, v in sums.items() if k.startswith("tth ")}
        peer_sums = {k: v[phase] for k, v in sums.items() if not k.startswith("tth ")}
        if not (tth_sums and peer_sums):
            continue
        v = drqn.verdict(tth_sums, peer_sums, report["max_trials"])
        verdicts[phase] = v
        ratio = "-" if v["ratio_trials"] is None else f"{v['ratio_trials']:.1f}"
        ratio_s = "-" if v["ratio_steps"] is None else f"{v['ratio_steps']:.1f}"
        print(f"\n{title}: best tth learner {v['best_tth']}, best peer {v['best_peer']}; the "
              f"peer's median over the tth learner's: {ratio} in trials, {ratio_s} in steps; "
              f"target (every seed solved, at least 10 times fewer trials): "
              f"{'met' if v['met'] else 'NOT met'}" + (f" ({v['note']})" if "note" in v else ""))
    return verdicts


def joined(reports: list[dict]) -> dict:
    """Kept reports as one: per learner, the runs of every seed (a seed in two reports is taken
    from the first; the same seed gives the same run); refused unless they ran with the same
    budget."""
    budgets = {r["max_trials"] for r in reports}
    if len(budgets) != 1:
        sys.exit(f"error: --table: the reports ran with different budgets {sorted(budgets)}")
    pairs = {tuple(task_names(r)) for r in reports}
    if len(pairs) != 1:
        sys.exit(f"error: --table: the reports ran on different tasks {sorted(pairs)}")
    out = {**reports[0], "models": {}}
    for report in reports:
        for name, runs in report["models"].items():
            have = out["models"].setdefault(name, [])
            seen = {r["seed"] for r in have}
            have += [r for r in runs if r["seed"] not in seen]
    for runs in out["models"].values():
        runs.sort(key=lambda r: r["seed"])
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--plan", type=Path, default=tth_sweep.PLAN, metavar="FILE",
                   help="the sweep plan of tth's learners and the pair of tasks (the shipped "
                        "plans/peers_side_by_side.toml: Fig. 1, then Fig. 5)")
    p.add_argument("--seeds", type=seed_range, default=seed_range("1-20"),
                   help="A-B: the seeds of every learner (1-20)")
    p.add_argument("--peer-seeds", type=seed_range,
                   help="A-B: the peers' seeds, when fewer than tth's (the peers cost minutes a run)")
    p.add_argument("--cells", nargs="+", default=list(drqn.CELLS), choices=list(drqn.CELLS))
    p.add_argument("--max-trials", type=int, default=5000, help="trials per phase, every learner")
    p.add_argument("--workers", type=int, default=1,
                   help="processes for the peers' runs and threads for tth sweep")
    p.add_argument("--no-peers", action="store_true", help="tth's learners alone")
    p.add_argument("--peers-from", type=Path, metavar="FILE",
                   help="the peers' runs from a report kept by --json, not run again")
    p.add_argument("--sweep-out", type=Path, metavar="DIR",
                   help="keep tth sweep's folder here (a rerun skips its recorded runs)")
    p.add_argument("--json", type=Path, metavar="FILE", help="keep the report (rewritten as it grows)")
    p.add_argument("--table", type=Path, nargs="+", metavar="FILE",
                   help="print the table of kept reports again, joined (runs of other seeds "
                        "side by side, e.g. of two commands run at once on two halves of the seeds)")
    args = p.parse_args(argv)
    if args.table:
        print_table(joined([json.loads(path.read_text()) for path in args.table]))
        return 0
    if args.max_trials < 1 or args.workers < 1:
        p.error("--max-trials and --workers must be at least 1")
    if args.no_peers and args.peers_from:
        p.error("--no-peers or --peers-from, not both")
    one_thread()
    report = {"provenance": provenance(), "trial_rule": "paper", "seeds": args.seeds,
              "max_trials": args.max_trials, "models": {}, "complete": False}

    def save(part: dict) -> None:
        if args.json:
            args.json.write_text(json.dumps(part, indent=1))

    if not args.plan.is_file():
        p.error(f"--plan {args.plan}: no such file")
    plan = tth_sweep.side_by_side_plan(args.seeds, args.max_trials, "paper", args.plan)
    report["plan"] = tth_sweep.plan_text(plan)
    scratch = tempfile.TemporaryDirectory()
    mazes = tth_sweep.task_files(plan, Path(scratch.name))
    records = tth_sweep.run_plan(plan, args.workers, args.sweep_out)
    report["tasks"] = tth_sweep.task_names(records)
    if [maze_name(m) for m in mazes] != report["tasks"]:
        sys.exit(f"error: the peers' mazes {[maze_name(m) for m in mazes]} are not the sweep's "
                 f"{report['tasks']}")
    for name, runs in tth_sweep.phases_by_learner(records).items():
        report["models"][f"tth {name}"] = runs
    save(report)
    if args.peers_from:
        kept = json.loads(args.peers_from.read_text())
        if kept.get("max_trials", kept.get("settings", {}).get("max_trials")) != args.max_trials:
            sys.exit(f"error: {args.peers_from}: its peers ran with another budget of trials")
        if task_names(kept) != task_names(report):
            sys.exit(f"error: {args.peers_from}: its peers ran on other tasks {task_names(kept)}")
        report["peers_from"] = str(args.peers_from)
        report["models"].update({k: v for k, v in kept["models"].items() if not k.startswith("tth ")})
    elif not args.no_peers:
        report["models"].update(run_peers(args, args.peer_seeds or args.seeds, report, save, mazes))
    report["complete"] = True
    report["verdicts"] = print_table(report)
    save(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
