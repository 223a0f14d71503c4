"""A recurrent Q-network peer (GRU or LSTM) on the project's Gymnasium environments, beside
tth's learners in the same run and on the same environments.

Tasks (``TASK``):

- ``fig1``: ``tth.gym.PathTask-v0``, the paper's Fig. 1, from scratch: trials until the greedy
  policy earns the reward (``stop`` at the goal).
- ``fig5``: Fig. 1 from scratch as above, then the changed goal of Fig. 5
  (``data/tasks/fig5.json``) with the same network: trials on Fig. 5 until its greedy policy
  earns the reward.
- ``khepera``: ``tth.gym.KheperaMaze-v0``, the simulated robot in the Fig. 1 maze, from
  scratch (each greedy check on a noise seed of its own). tth's four trial learners are run
  in the simulator by ``tth sweep`` with the plan ``plans/peers_khepera.toml`` in the same
  command.
- ``tmaze``: ``tth.gym.TMaze-v0`` (``--length N``), Bakker's T-maze: environment steps until
  the greedy policy is optimal from both starts (``N`` moves east and the right turn). tth's
  Q-learner is run by ``tth bench-rl tmaze`` in the same command.
- ``side-by-side``: Fig. 1 from scratch, then Fig. 5 after Fig. 1, under one trial rule
  (``--trial-rule``, the paper's unless told), on the same seeds: tth's four trial learners
  (``continual``, ``continual-robust``, ``q``, ``q-replay``, each from a zero network) through
  the sweep plan ``plans/peers_side_by_side.toml`` run by ``tth sweep``, and the GRU and the
  LSTM peers on ``tth.gym.PathTask-v0`` over the same maze files; one table per phase.

The peer: the observation and the previous action (one-hot, zero at the start) into a
one-layer GRU or LSTM of ``--hidden`` units (16) and a linear read-out of one utility per
action. Epsilon-greedy with a fixed ``--epsilon`` (0.1). Whole-episode replay: every episode
is stored (the last ``--capacity``, 1,000), and after each one ``--batch`` (16) stored episodes
are replayed whole from the reset state (Adam, ``--lr`` 0.001, Huber loss, one step) towards
``r + gamma max_a Q_target`` (no bootstrap after a terminal step, a bootstrap after a truncated
one); the target network is copied every ``--target-every`` (20) episodes. Gamma is the task's:
0.91 for the paper's tasks, 0.98 for the T-maze (``tth bench-rl``'s). None of these constants
was tuned on the seeds reported. Trials (episodes) and environment steps of learning are both
reported; the greedy checks after every trial learn nothing and are not counted.

``--trial-rule RULE`` is handed to the environment as ``trial_rule=RULE`` when its constructor
takes it (an environment without the keyword is refused rather than silently run on another
rule).

    nice -n 10 python examples/python/peers/drqn.py fig1 --runs 5
    nice -n 10 python examples/python/peers/drqn.py tmaze --length 10 --runs 3
    nice -n 10 python examples/python/peers/drqn.py side-by-side --runs 20 --trial-rule paper
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import sys
import time
from pathlib import Path

import gymnasium
import numpy as np
import torch

import tth

from recurrent_q import CELLS, Drqn
from common import REPO, fmt, median, one_thread, provenance, run_tth_json, seeds_of
import tth_sweep

ENV_IDS = {
    "fig1": "tth.gym.PathTask-v0",
    "fig5": "tth.gym.PathTask-v0",
    "khepera": "tth.gym.KheperaMaze-v0",
    "tmaze": "tth.gym.TMaze-v0",
}
# Maze files, not task files: under the paper's rule the path task runs on the maze's grid.
FIG1_MAZE = REPO / "mazes" / "fig1.maze"
FIG5_MAZE = REPO / "mazes" / "fig5.maze"
# tth's learners in the simulator (the khepera task).
KHEPERA_PLAN = REPO / "plans" / "peers_khepera.toml"
# The network of tth's learners from scratch (as examples/python/sb3_vs_tth.py).
UTILITIES = {"inputs": 4, "outputs": 4, "growth": {"rule": {"difference": {"theta": 0.01}}}}


def make_env(name: str, args, **extra):
    """The Gymnasium environment of task `name`, with the trial rule when one was asked for
    (checked on the environment made: one that ignored or refused it is not run)."""
    env_id = ENV_IDS[name]
    if env_id not in gymnasium.registry:
        sys.exit(f"error: {env_id} is not registered by this tth package")
    kwargs = dict(extra)
    if name == "tmaze":
        kwargs["length"] = args.length
    if args.trial_rule is not None:
        kwargs["trial_rule"] = args.trial_rule
    try:
        env = gymnasium.make(env_id, **kwargs)
    except TypeError as e:
        sys.exit(f"error: {env_id} with {sorted(kwargs)}: {e}")
    if args.trial_rule is not None and getattr(env.unwrapped, "trial_rule", None) != args.trial_rule:
        sys.exit(f"error: --trial-rule {args.trial_rule}: {env_id} runs under "
                 f"{getattr(env.unwrapped, 'trial_rule', None)}")
    return env


def episode_cap(env, default: int) -> int:
    spec = env.spec
    return spec.max_episode_steps if spec and spec.max_episode_steps else default


def greedy_solves(learner: Drqn, env, task: str, args, check: int) -> bool:
    cap = episode_cap(env, args.max_decisions)
    if task == "tmaze":
        # Optimal is N moves east and the right turn: every reward 0 until the turn's 4. A
        # check is cut at its first non-zero reward or its N + 1st step, where its verdict is
        # known (it learns nothing, and a greedy T-maze episode is deterministic).
        for start in (0, 1):
            ret, steps, *_ = learner.run(env, False, check, start, args.length + 1, stop_on_reward=True)
            if not (ret == 4.0 and steps == args.length + 1):
                return False
        return True
    ret, *_ = learner.run(env, False, check, 0, cap)
    return ret > 0


def peer_phase(learner: Drqn, env, task, args, seed, trial_budget, step_budget):
    """Trials until the greedy policy solves `env`: (trials or None, steps spent)."""
    cap = episode_cap(env, args.max_decisions)
    starts = 2 if task == "tmaze" else 1
    trials = steps = 0
    # Checked before the first trial too: after Fig. 1 the network may already take Fig. 5.
    if greedy_solves(learner, env, task, args, seed * 7_919):
        return 0, 0
    while trials < trial_budget and steps < step_budget:
        start = int(learner.rng.integers(starts))
        _, n, rows, actions, rewards, term = learner.run(env, True, seed * 1_000_003 + trials, start, cap)
        trials += 1
        steps += n
        learner.remember_and_learn(rows, actions, rewards, term)
        if greedy_solves(learner, env, task, args, seed * 7_919 + trials):
            return trials, steps
    return None, steps


def peer_run(cell, task, args, seed):
    env = make_env("fig1" if task == "fig5" else task, args)
    gamma = 0.98 if task == "tmaze" else 0.91
    learner = Drqn(cell, int(env.observation_space.shape[0]), int(env.action_space.n), args, gamma, seed)
    t0 = time.perf_counter()
    trials, steps = peer_phase(learner, env, task, args, seed, args.max_trials, args.max_steps)
    out = {"seed": seed, "trials": trials, "steps": steps}
    if task == "fig5":
        out = {"seed": seed, "fig1_trials": trials, "fig1_steps": steps, "trials": None, "steps": 0}
        if trials is not None:
            env5 = make_env("fig5", args, task=str(FIG5_MAZE))
            t5, s5 = peer_phase(learner, env5, "fig5", args, seed + 500_000, args.max_trials, args.max_steps)
            out.update(trials=t5, steps=s5)
    out["seconds"] = time.perf_counter() - t0
    return out


def tth_phase(learner, env, continual: bool, budget: int, seed: int):
    """Trials of a tth learner until its greedy path solves `env`: (trials or None, steps,
    the trial at which its utilities diverged or None, the greedy checks that reached the goal
    only through tied utilities). The environment's seeds (the simulator's noise) are the
    peer's: trial k of run `seed` on `seed * 1_000_003 + k`, the greedy check after it on
    `seed * 7_919 + k`. A greedy path breaks ties at random: under the paper's rule a path
    that reaches the goal through tied decisions is a lucky walk, not a learned one, so it
    does not count as solving."""
    trials = steps = lucky = 0

    def solves(check: int) -> bool:
        nonlocal lucky
        path = learner.greedy(env, seed=check)
        lucky += int(path["solved"] and path["tied_decisions"] > 0)
        return path["solved"] and path["tied_decisions"] == 0

    solved = solves(seed * 7_919)
    while not solved and trials < budget:
        trials += 1
        try:
            record = learner.trial(env, number=trials, seed=seed * 1_000_003 + trials)
        except tth.DivergenceError as e:
            # A run whose utilities left the bound is stopped there, not solved.
            print(f"diverged: {e}", file=sys.stderr, flush=True)
            return None, steps, trials, lucky
        steps += record["step_count"]
        # LTM changes only when a rewarded trial is replayed into it: judge it then.
        if not continual or record["solved"]:
            solved = solves(seed * 7_919 + trials)
    return (trials if solved else None), steps, None, lucky


def tth_run(kind, task, args, seed):
    env = make_env("fig1" if task == "fig5" else task, args)
    net = tth.Tth(UTILITIES)
    learner = tth.ContinualLearner(net, seed=seed) if kind == "continual" else tth.QLearner(net, seed=seed)
    t0 = time.perf_counter()
    trials, steps, diverged, lucky = tth_phase(learner, env, kind == "continual", args.max_trials, seed)
    out = {"seed": seed, "trials": trials, "steps": steps, "diverged_at": diverged, "lucky_checks": lucky}
    if task == "fig5":
        out = {"seed": seed, "fig1_trials": trials, "fig1_steps": steps, "fig1_diverged_at": diverged,
               "trials": None, "steps": 0, "diverged_at": None}
        lucky1 = lucky
        if trials is not None:
            env5 = make_env("fig5", args, task=str(FIG5_MAZE))
            t5, s5, d5, lucky = tth_phase(learner, env5, kind == "continual", args.max_trials, seed + 500_000)
            out.update(trials=t5, steps=s5, diverged_at=d5, fig1_lucky_checks=lucky1, lucky_checks=lucky)
    out["seconds"] = time.perf_counter() - t0
    return out


def tmaze_tth(args, seeds):
    """`tth bench-rl tmaze` with the same seeds and budget: its TTH Q-learner's runs."""
    report = run_tth_json(["bench-rl", "tmaze", "--length", str(args.length), "--seed", str(seeds[0]),
                           "--runs", str(len(seeds)), "--budget", str(args.max_steps)])
    out = {}
    for learner in report["learners"]:
        name = learner["learner"]
        out["tth" if name == "tth" else f"tth {name}"] = [
            {"seed": r["seed"], "trials": r.get("trials") if r["solved"] else None,
             "steps": r["steps"], "units": r.get("units"), "height": r.get("height")}
            for r in learner["runs"]
        ]
    return out


def khepera_tth(args, seeds):
    """tth's four trial learners from scratch in the simulator (`tth sweep` with the plan
    `plans/peers_khepera.toml`, this run's seeds, budget and rule): their runs on Fig. 1."""
    plan = tth_sweep.side_by_side_plan(seeds, args.max_trials, args.trial_rule or "paper", KHEPERA_PLAN)
    out = {}
    for name, runs in tth_sweep.phases_by_learner(tth_sweep.run_plan(plan, 1)).items():
        out[f"tth {name}"] = [
            {"seed": r["seed"], "trials": r["fig1"]["trials"], "steps": r["fig1"]["steps"],
             "units": r["fig1"].get("units"), "endings": r["fig1"].get("endings"),
             "error": r["error"], "diverged_at": diverged_at(r["error"])}
            for r in runs
        ]
    return out


def diverged_at(error: str | None) -> int | None:
    """The trial a sweep record's error says the utilities diverged at (`trial N, ...`)."""
    if not error or "diverged" not in error or "trial " not in error:
        return None
    digits = error.split("trial ", 1)[1].split(",", 1)[0]
    return int(digits) if digits.isdigit() else None


def side_by_side_peer(job) -> dict:
    """One peer run of the side-by-side comparison: Fig. 1 from scratch, then (if solved)
    Fig. 5 with the same network, optimiser and replay memory (a worker process's job)."""
    cell, args, seed = job
    one_thread()
    # The plan's two maze files (from_scratch.py --plan); Fig. 1 and Fig. 5 unless told.
    first, second = getattr(args, "mazes", None) or (FIG1_MAZE, FIG5_MAZE)
    env1 = make_env("fig1", args, task=str(first))
    obs, actions = int(env1.observation_space.shape[0]), int(env1.action_space.n)
    learner = Drqn(cell, obs, actions, args, 0.91, seed)
    t0 = time.perf_counter()
    t1, s1 = peer_phase(learner, env1, "fig1", args, seed, args.max_trials, args.max_steps)
    fig5 = {"trials": None, "steps": 0, "reached": False}
    if t1 is not None:
        env5 = make_env("fig5", args, task=str(second))
        t5, s5 = peer_phase(learner, env5, "fig5", args, seed + 500_000, args.max_trials, args.max_steps)
        fig5 = {"trials": t5, "steps": s5, "reached": True}
    return {"seed": seed, "fig1": {"trials": t1, "steps": s1, "reached": True}, "fig5": fig5,
            "seconds": time.perf_counter() - t0}


def nearest_rank(values: list[float], q: float) -> float | None:
    """The q-quantile by nearest rank (a value some run took, never an interpolation)."""
    if not values:
        return None
    v = sorted(values)
    return v[max(0, math.ceil(q * len(v)) - 1)]


def phase_summary(runs: list[dict], phase: str) -> dict:
    ok = [r[phase] for r in runs if r[phase]["trials"] is not None]
    trials = [p["trials"] for p in ok]
    steps = [p["steps"] for p in ok]
    return {"solved": len(ok), "runs": len(runs), "median_trials": median(trials),
            "p90_trials": nearest_rank(trials, 0.9), "most_trials": max(trials, default=None),
            "median_steps": median(steps), "most_steps": max(steps, default=None)}


def best_of(summaries: dict[str, dict]) -> tuple[str, dict] | None:
    """The learner that solved the most runs, then the lowest median of trials."""
    ranked = sorted(summaries.items(), key=lambda kv: (-kv[1]["solved"], kv[1]["median_trials"] or 0))
    return ranked[0] if ranked and ranked[0][1]["solved"] else None


def verdict(tth_sums: dict[str, dict], peer_sums: dict[str, dict], budget: int) -> dict:
    """Whether a tth learner solves every run with a median at least 10 times below the best
    peer's (the peer's median over the runs it solved: its unsolved runs would only raise it)."""
    peer = best_of(peer_sums)
    complete = {k: v for k, v in tth_sums.items() if v["solved"] == v["runs"]}
    best = best_of(complete) or best_of(tth_sums)
    out = {"best_tth": best and best[0], "best_peer": peer and peer[0], "ratio_trials": None,
           "ratio_steps": None, "met": False}
    if best is None:
        out["note"] = "no tth learner solved a run"
        return out
    tth_med, tth_steps = best[1]["median_trials"], best[1]["median_steps"]
    if peer is None:
        out["note"] = f"no peer solved a run within {budget:,} trials"
        out["met"] = best[1]["solved"] == best[1]["runs"] and 10 * tth_med <= budget
        return out
    peer_med, peer_steps = peer[1]["median_trials"], peer[1]["median_steps"]
    out["ratio_trials"] = peer_med / tth_med if tth_med else None
    out["ratio_steps"] = peer_steps / tth_steps if tth_steps else None
    # Both at 0 trials (each network already takes the new goal) is a tie, not 10 times below.
    out["met"] = best[1]["solved"] == best[1]["runs"] and 10 * tth_med <= peer_med and tth_med < peer_med
    return out


PHASES = {"fig1": "Fig. 1 from scratch", "fig5": "Fig. 5 after Fig. 1 (Fig. 5's trials)"}


def phase_table(title: str, models: dict[str, list[dict]], phase: str) -> dict[str, dict]:
    """Prints one phase's table; returns its summaries."""
    sums = {name: phase_summary(runs, phase) for name, runs in models.items() if runs}
    print(f"\n{title}\n")
    print("| learner | solved | median trials | p90 trials | most trials | median steps | most steps |")
    print("|---|---|---|---|---|---|---|")
    for name, v in sums.items():
        print(f"| {name} | {v['solved']} of {v['runs']} | {count(v['median_trials'])} | "
              f"{count(v['p90_trials'])} | {count(v['most_trials'])} | "
              f"{count(v['median_steps'])} | {count(v['most_steps'])} |")
    return sums


def count(x: float | None) -> str:
    """A count, or a median halfway between two (never rounded to a count no run took)."""
    return fmt(x, 0 if x is None or float(x).is_integer() else 1)


def tables(models: dict[str, list[dict]], args) -> dict:
    """Prints one table per phase and the verdicts; returns the summaries and verdicts. The
    verdicts are on the seeds every learner finished (all of them, unless a run was stopped
    part-way); the learners that finished more are then shown on all of theirs too."""
    out = {"summaries": {}, "verdicts": {}, "all_seeds": {}}
    seeds_of_model = {name: {r["seed"] for r in runs} for name, runs in models.items() if runs}
    common = sorted(set.intersection(*seeds_of_model.values()))
    if not common:
        sys.exit("error: no seed was finished by every learner")
    on_common = {n: [r for r in runs if r["seed"] in common] for n, runs in models.items() if runs}
    longer = {n: runs for n, runs in models.items() if runs and len(runs) > len(common)}
    print(f"\nSeeds {common[0]}-{common[-1]} ({len(common)}), trial rule `{args.trial_rule}`, budget "
          f"{args.max_trials:,} trials per phase (Fig. 5 only after Fig. 1 solved), torch "
          f"{torch.__version__}, one thread. Trials and steps (decisions taken while learning; greedy "
          "checks not counted) over the solved runs; p90 by nearest rank.")
    for phase, title in PHASES.items():
        sums = phase_table(title, on_common, phase)
        out["summaries"][phase] = sums
        tth_sums = {k: v for k, v in sums.items() if k.startswith("tth ")}
        peer_sums = {k: v for k, v in sums.items() if not k.startswith("tth ")}
        if tth_sums and peer_sums:
            v = verdict(tth_sums, peer_sums, args.max_trials)
            out["verdicts"][phase] = v
            ratio = "-" if v["ratio_trials"] is None else f"{v['ratio_trials']:.1f}"
            ratio_s = "-" if v["ratio_steps"] is None else f"{v['ratio_steps']:.1f}"
            print(f"\nbest tth learner {v['best_tth']}, best peer {v['best_peer']}: the peer's median "
                  f"over the tth learner's {ratio} in trials, {ratio_s} in steps; target (every run "
                  f"solved, at least 10 times fewer trials): {'met' if v['met'] else 'NOT met'}"
                  + (f" ({v['note']})" if "note" in v else ""))
        if longer:
            out["all_seeds"][phase] = phase_table(f"{title}, every seed these learners finished", longer, phase)
    return out


def peer_runs(args, seeds, cells):
    """Yields (cell, run) of the side-by-side peers, seed by seed and both cells of a seed
    before the next seed, so that a run stopped part-way has the same seeds for every peer;
    `args.workers` processes."""
    jobs = [(cell, args, s) for s in seeds for cell in cells]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(args.workers) as pool:
        for (cell, _, _), run in zip(jobs, pool.imap(side_by_side_peer, jobs)):
            yield cell, run


def side_by_side(args, seeds, progress=None) -> dict:
    """Runs tth's four learners (one `tth sweep`) and the peers on the same seeds and rule,
    prints one table per phase and the verdicts; returns the report kept by `--json`."""
    plan = tth_sweep.side_by_side_plan(seeds, args.max_trials, args.trial_rule)
    models: dict[str, list[dict]] = {}
    if not args.no_tth:
        for name, runs in tth_sweep.phases_by_learner(tth_sweep.run_plan(plan, args.workers, args.sweep_out)).items():
            models[f"tth {name}"] = runs
    # With `--json`, the runs so far are written after each one.
    peers = {cell: f"{cell.upper()}-{args.hidden} recurrent Q-network" for cell in args.cells}
    for name in peers.values():
        models[name] = []
    for cell, run in peer_runs(args, seeds, args.cells):
        models[peers[cell]].append(run)
        print(f"{cell} seed {run['seed']}: Fig. 1 {run['fig1']['trials']} trials "
              f"({run['fig1']['steps']} steps), Fig. 5 {run['fig5']['trials']} trials "
              f"({run['fig5']['steps']} steps), {run['seconds']:.0f} s", file=sys.stderr, flush=True)
        if progress is not None:
            progress({"plan": tth_sweep.plan_text(plan), "models": models, "complete": False})
    report = {"plan": tth_sweep.plan_text(plan), "models": models, "complete": True}
    report.update(tables(models, args))
    return report


def run_steps(run: dict) -> str:
    """A run's steps in the table, and how it ended when it did not solve the task (a sweep
    record of a run that diverged keeps no steps)."""
    if run["trials"] is not None:
        return fmt(run["steps"], 0)
    if run.get("diverged_at") is not None:
        steps = f"{fmt(run['steps'], 0)} " if run["steps"] else ""
        return f"{steps}(diverged at trial {run['diverged_at']:,})"
    return f"{fmt(run['steps'], 0)} (not solved)"


def print_runs(report: dict, args) -> None:
    """The table of a single-task report (fig1, fig5, khepera, tmaze): solved runs, trials and
    steps, and the units and height tth's learners grew (where the records have them)."""
    seeds = report["seeds"]
    what = {"fig1": "Fig. 1 from scratch", "fig5": "Fig. 5 after Fig. 1 (Fig. 5's trials)",
            "khepera": "the simulated maze (Fig. 1) from scratch", "tmaze": f"T-maze N = {args.length}"}
    budget = f"{args.max_steps:,} steps" if args.task == "tmaze" else f"{args.max_trials:,} trials"
    print(f"\n{what[args.task]}, seeds {seeds[0]}-{seeds[-1]}, budget {budget} per phase, trial rule "
          f"{args.trial_rule or 'the environment default'}, torch {report['provenance']['torch']}, "
          "one thread\n")
    print("| learner | solved | median trials | median steps | steps of each run | units (median, range) | height (most) |")
    print("|---|---|---|---|---|---|---|")
    for name, runs in report["models"].items():
        ok = [r for r in runs if r["trials"] is not None]
        each = ", ".join(run_steps(r) for r in runs)
        units = [r["units"] for r in runs if r.get("units") is not None]
        heights = [r["height"] for r in runs if r.get("height") is not None]
        # A median halfway between two runs is printed as such, not rounded to a count.
        grown = f"{count(median(units))} ({min(units)}-{max(units)})" if units else "-"
        print(f"| {name} | {len(ok)} of {len(runs)} | {count(median([r['trials'] for r in ok]))} | "
              f"{count(median([r['steps'] for r in ok]))} | {each} | {grown} | "
              f"{max(heights) if heights else '-'} |")


def parser() -> argparse.ArgumentParser:
    """The command line (from_scratch.py takes its defaults from here too)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("task", choices=[*ENV_IDS, "side-by-side"])
    p.add_argument("--length", type=int, help="the T-maze's corridor (tmaze)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--cells", nargs="+", default=["gru", "lstm"], choices=list(CELLS))
    p.add_argument("--hidden", type=int, default=16)
    p.add_argument("--epsilon", type=float, default=0.1)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--capacity", type=int, default=1000)
    p.add_argument("--target-every", type=int, default=20)
    p.add_argument("--max-trials", type=int, default=5000, help="trials per phase (path tasks)")
    p.add_argument("--max-steps", type=int, help="environment steps per phase (T-maze: 500,000)")
    p.add_argument("--max-decisions", type=int, default=100,
                   help="decisions per episode when the environment sets no limit")
    p.add_argument("--trial-rule", help="passed to the environment as trial_rule=")
    p.add_argument("--no-tth", action="store_true", help="run the peer alone")
    p.add_argument("--workers", type=int, default=1,
                   help="side-by-side: processes for the peers' runs and threads for tth sweep")
    p.add_argument("--json", help="write every run's record here")
    p.add_argument("--sweep-out", type=Path, metavar="DIR",
                   help="side-by-side: keep tth sweep's folder here (a rerun skips its recorded runs)")
    p.add_argument("--table", metavar="FILE",
                   help="print the tables of a report written by --json (side-by-side: a run "
                        "stopped part-way included, its peers over the seeds they finished)")
    return p


def main(argv=None) -> int:
    p = parser()
    args = p.parse_args(argv)
    if not args.table and (args.task == "tmaze") != (args.length is not None):
        p.error("--length is for the T-maze, and the T-maze needs it")
    if args.max_steps is None:
        args.max_steps = 500_000 if args.task == "tmaze" else 10**12
    if args.task == "tmaze":
        args.max_trials = 10**12
    one_thread()
    seeds = seeds_of(args.seed, args.runs)
    if args.table and args.task != "side-by-side":
        saved = json.loads(Path(args.table).read_text())
        for key in ("length", "max_steps", "max_trials", "trial_rule"):
            setattr(args, key, saved["settings"][key])
        # Reports written before bench-rl's own learner was named plain "tth".
        saved["models"] = {("tth" if k == "tth tth" else k): v for k, v in saved["models"].items()}
        print_runs(saved, args)
        return 0
    if args.task == "side-by-side":
        if args.workers < 1:
            p.error("--workers must be at least 1")
        args.trial_rule = args.trial_rule or "paper"
        if args.table:
            saved = json.loads(Path(args.table).read_text())
            args.trial_rule, args.max_trials = saved["trial_rule"], saved["settings"]["max_trials"]
            tables(saved["models"], args)
            return 0
        report = {"provenance": provenance(), "task": args.task, "seeds": seeds,
                  "trial_rule": args.trial_rule,
                  "settings": {k: str(v) if isinstance(v, Path) else v
                               for k, v in vars(args).items() if k != "json"}}
        def save(part):
            Path(args.json).write_text(json.dumps({**report, **part}, indent=1))

        report.update(side_by_side(args, seeds, save if args.json else None))
        if args.json:
            Path(args.json).write_text(json.dumps(report, indent=1))
        return 0
    report = {"provenance": provenance(), "task": args.task, "seeds": seeds, "models": {},
              "trial_rule": args.trial_rule, "settings": {k: v for k, v in vars(args).items() if k != "json"}}
    def save():
        # After every run: a run stopped part-way keeps what it finished (`--table` reads it).
        if args.json:
            Path(args.json).write_text(json.dumps(report, indent=1))

    if not args.no_tth:
        if args.task == "tmaze":
            report["models"].update(tmaze_tth(args, seeds))
        elif args.task == "khepera":
            report["models"].update(khepera_tth(args, seeds))
            save()
        else:
            for kind in ("continual", "q"):
                runs = report["models"][f"tth {kind}"] = []
                for s in seeds:
                    runs.append(tth_run(kind, args.task, args, s))
                    print(f"tth {kind} seed {s}: {runs[-1]}", file=sys.stderr, flush=True)
                    save()
    for cell in args.cells:
        runs = report["models"][f"{cell.upper()}-{args.hidden} recurrent Q-network"] = []
        for s in seeds:
            runs.append(peer_run(cell, args.task, args, s))
            print(f"{cell} seed {s}: {runs[-1]}", file=sys.stderr, flush=True)
            save()

    report["complete"] = True
    save()
    print_runs(report, args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
