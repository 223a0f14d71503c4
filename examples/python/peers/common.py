"""What every peer script shares: one CPU thread, the `tth` binary, the run's provenance.

The peers are measured against the engine in the same run, so each script starts the `tth`
binary itself (``$TTH_BIN``, else the workspace's ``target/release/tth``, else ``tth`` on the
``PATH``) and reads its ``--json`` report.
"""

from __future__ import annotations

import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Iterable

import torch

REPO = Path(__file__).resolve().parents[3]


def one_thread() -> None:
    """PyTorch on one CPU thread: the machine is shared, and per-call cost dominates anyway."""
    torch.set_num_threads(1)
    # Settable once per process only (a pool's worker calls this before each of its jobs).
    if torch.get_num_interop_threads() != 1:
        torch.set_num_interop_threads(1)


def tth_binary() -> str:
    """The `tth` binary to measure the engine with."""
    explicit = os.environ.get("TTH_BIN")
    if explicit:
        return explicit
    built = REPO / "target" / "release" / "tth"
    if built.is_file():
        return str(built)
    found = shutil.which("tth")
    if found is None:
        sys.exit("error: no tth binary: build it (cargo build --release) or set TTH_BIN")
    return found


def run_tth_json(args: Iterable[str]) -> dict:
    """Runs `tth ARGS --json FILE` and returns the report; the command line is printed."""
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "report.json"
        command = [tth_binary(), *args, "--json", str(out)]
        print("$ " + " ".join(["tth", *args, "--json", "FILE"]), file=sys.stderr, flush=True)
        done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"error: tth exited with {done.returncode}:\n{done.stderr}")
        return json.loads(out.read_text())


def provenance() -> dict:
    """Date, machine and versions, for the record of a run."""
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "python": platform.python_version(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
    }


def seeds_of(seed: int, runs: int) -> list[int]:
    """Seeds `seed, seed+1, ...` as `tth --seed --runs` numbers them."""
    if runs < 1:
        sys.exit("error: --runs must be at least 1")
    return list(range(seed, seed + runs))


def median(values: list[float]) -> float | None:
    if not values:
        return None
    v = sorted(values)
    n = len(v)
    return float(v[n // 2]) if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2


def mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def fmt(x: float | None, digits: int = 1) -> str:
    return "-" if x is None else f"{x:,.{digits}f}"
