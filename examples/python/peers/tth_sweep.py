"""tth's learners from scratch, Fig. 1 then Fig. 5 after Fig. 1, through a sweep plan run by
the `tth` binary: the one way that reaches all four trial learners (`continual`,
`continual-robust`, `q`, `q-replay`; the Python package has no robust continual learner).

The plan is the shipped ``plans/peers_side_by_side.toml``; what a command line changes (its
seeds, its budget of trials per task, its trial rule) is written into a copy of it, with the
maze paths made absolute, so that the copy runs from any folder and says everything the run
did. A copy is read back and compared with what was meant before it is run.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path
from typing import Any

from common import REPO, tth_binary

PLAN = REPO / "plans" / "peers_side_by_side.toml"


def _toml_value(v: Any) -> str:
    """A scalar or a list of scalars as TOML (what a side-by-side plan holds)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise ValueError(f"a side-by-side plan holds no {type(v).__name__} values")


def plan_text(plan: dict[str, Any]) -> str:
    """The plan as TOML: top-level scalars, then the arrays of tables (`files`, `learners`)."""
    lines, tables = [], []
    for key, value in plan.items():
        if isinstance(value, list) and value and all(isinstance(x, dict) for x in value):
            tables.append((key, value))
        else:
            lines.append(f"{key} = {_toml_value(value)}")
    for key, rows in tables:
        for row in rows:
            lines += ["", f"[[{key}]]"]
            lines += [f"{k} = {_toml_value(v)}" for k, v in row.items()]
    return "\n".join(lines) + "\n"


def side_by_side_plan(seeds: list[int], max_trials: int, trial_rule: str,
                      source: Path = PLAN) -> dict[str, Any]:
    """The shipped plan `source` with these seeds, this budget per task and this rule."""
    plan = tomllib.loads(source.read_text())
    plan["seeds"] = list(seeds)
    plan["trial_rule"] = trial_rule
    for files in plan.get("files", []):
        files["tasks"] = [str((source.parent / t).resolve()) for t in files["tasks"]]
    for learner in plan["learners"]:
        learner["max_trials"] = max_trials
    return plan


def task_files(plan: dict[str, Any], scratch: Path) -> list[Path]:
    """The plan's two tasks as maze files, for the peers: its one `[[files]]` pair, or the
    pair of its one `[[generated]]` table written by `tth maze generate` (the generator the
    sweep runs: the same kind, events, seed and change give the same maze)."""
    files, generated = plan.get("files", []), plan.get("generated", [])
    if len(files) + len(generated) != 1:
        sys.exit("error: a side-by-side plan has one [[files]] or one [[generated]] table")
    if files:
        tasks = [Path(t) for t in files[0]["tasks"]]
        if len(tasks) != 2:
            sys.exit(f"error: a side-by-side plan's [[files]] has two tasks, not {len(tasks)}")
        return tasks
    g = generated[0]
    one = {k: g.get(k) for k in ("kinds", "events", "seeds", "changes")}
    if any(not isinstance(v, list) or len(v) != 1 for v in one.values()):
        sys.exit("error: a side-by-side plan's [[generated]] names one kind, one event count, "
                 f"one seed and one change, not {one}")
    kind, events, seed, change = (v[0] for v in one.values())
    out = []
    for name, extra in (("original", []), ("changed", ["--changed", change])):
        path = scratch / f"{name}.maze"
        subprocess.run([tth_binary(), "maze", "generate", "--kind", kind, "--events", str(events),
                        "--seed", str(seed), "--out", str(path), *extra], check=True)
        out.append(path)
    return out


def run_plan(plan: dict[str, Any], threads: int, keep: Path | None = None) -> list[dict[str, Any]]:
    """Runs the plan with `tth sweep` and returns its records (one per learner and seed).
    `keep`: the sweep's output folder, kept (a rerun into it skips the runs recorded there,
    as `tth sweep` does); else a scratch folder."""
    text = plan_text(plan)
    if tomllib.loads(text) != plan:
        raise AssertionError("the plan written is not the plan meant")
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "plan.toml"
        path.write_text(text)
        out = keep if keep is not None else Path(scratch) / "runs"
        command = [tth_binary(), "sweep", str(path), "--out", str(out), "--threads", str(threads)]
        print(f"$ tth sweep {plan['name']} (seeds {plan['seeds'][0]}-{plan['seeds'][-1]}, "
              f"{plan['learners'][0]['max_trials']} trials per task, rule {plan['trial_rule']}) "
              f"--out {out if keep is not None else 'DIR'} --threads {threads}", file=sys.stderr, flush=True)
        done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"error: tth sweep exited with {done.returncode}:\n{done.stderr}")
        return [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines() if line]


def phase_of(stage: dict[str, Any] | None) -> dict[str, Any]:
    """One task's result: trials until the greedy path solved it (None: not within the
    budget), the decisions of those trials (the environment steps), how the trials ended."""
    if stage is None:
        return {"trials": None, "steps": 0, "reached": False}
    return {
        "trials": stage["solved_at"],
        "steps": stage["trials"]["decisions"],
        "trials_run": stage["trials"]["count"],
        "endings": stage["trials"].get("endings", {}),
        "units": stage["units"],
        "reached": True,
    }


def phases_by_learner(records: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """Per learner, per seed (in seed order): the Fig. 1 and the Fig. 5 phase. Fig. 5 counts
    only after a Fig. 1 solved (the runner goes on to it either way, as the peer does not)."""
    out: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        name = r["entry"]["learner"]["name"]
        stages = r.get("stages", [])
        fig1 = phase_of(stages[0] if stages else None)
        fig5 = phase_of(stages[1] if len(stages) > 1 else None)
        if fig1["trials"] is None:
            fig5 = {"trials": None, "steps": 0, "reached": False}
        out.setdefault(name, []).append(
            {"seed": r["entry"]["seed"], "fig1": fig1, "fig5": fig5, "error": r.get("error"),
             "trial_rule": r.get("trial_rule"), "seconds": r["seconds"]}
        )
    for runs in out.values():
        runs.sort(key=lambda run: run["seed"])
    return out


def task_names(records: list[dict[str, Any]]) -> list[str]:
    """The names of the two tasks the records ran (every record of a side-by-side plan runs
    the same pair)."""
    pairs = {tuple(t["name"] for t in r["entry"]["tasks"]) for r in records}
    if len(pairs) != 1:
        sys.exit(f"error: a side-by-side plan runs one pair of tasks, these records ran {sorted(pairs)}")
    return list(pairs.pop())
