"""Stable-Baselines3's recurrent PPO against tth's own learners on the decision-level task.

The task is `tth.gym.PathTask-v0`, the paper's Fig. 1 reduced to its decision points: seven
decisions, four actions each, a wrong action ends the episode without reward, `stop` at the
goal earns 1. Three sensations repeat along the path (`no_light` three times, `light_left`
twice), so a memoryless policy cannot solve it: the LSTM of RecurrentPPO and the high-level
units of a TTH are what carry the context.

Each learner counts trials (episodes) until its greedy policy (for PPO the deterministic
policy with its LSTM state carried along the episode) earns the reward, and the wall time and
the process's CPU time to get there (on a shared machine the CPU time is the fairer figure):

- RecurrentPPO (sb3-contrib, MlpLstmPolicy, the library's default hyperparameters), from
  scratch, evaluated after every rollout of `n_steps` steps;
- tth's continual learner (the paper's Fig. 4) after imitation of the teacher's seven events;
- tth's continual learner from scratch (a zero network with the paper's utility parameters);
- tth's Q-learner from scratch (the same network), the other baseline of docs/library.md.

Run (one thread, at low priority, as the figures of docs/library.md were made):

    pip install -r examples/python/requirements.txt
    (cd tth-py && maturin develop --release)
    nice -n 10 python examples/python/sb3_vs_tth.py --seeds 1 2 3 --json sb3.json
"""

import argparse
import json
import platform
import time

import gymnasium
import numpy as np
import torch

import tth

ENV_ID = "tth.gym.PathTask-v0"
UTILITIES = {"inputs": 4, "outputs": 4, "growth": {"rule": {"difference": {"theta": 0.01}}}}


class Clock:
    """Wall time and this process's CPU time since it was made."""

    def __init__(self):
        self.wall, self.cpu = time.perf_counter(), time.process_time()

    def read(self):
        return time.perf_counter() - self.wall, time.process_time() - self.cpu


def greedy_solves(learner, env) -> bool:
    return learner.greedy(env)["solved"]


def tth_continual(seed, imitate, max_trials):
    """Trials of the continual learner until LTM's greedy path solves Fig. 1."""
    env = gymnasium.make(ENV_ID)
    clock = Clock()
    net = tth.Tth() if imitate else tth.Tth(UTILITIES)
    if imitate:
        inputs, targets = env.unwrapped.demonstration()
        tth.SupervisedTrainer(max_epochs=30).train(net, [inputs], [targets])
        net.set_growth(UTILITIES["growth"])
    learner = tth.ContinualLearner(net, seed=seed)
    trials, solved = 0, greedy_solves(learner, env)
    while not solved and trials < max_trials:
        trials += 1
        # LTM changes only when a rewarded trial is replayed into it: judge it then.
        if learner.trial(env, number=trials)["solved"]:
            solved = greedy_solves(learner, env)
    return (trials if solved else None), clock.read()


def tth_q_learning(seed, max_trials):
    """Trials of Q-learning from scratch until the greedy path solves Fig. 1."""
    env = gymnasium.make(ENV_ID)
    clock = Clock()
    learner = tth.QLearner(tth.Tth(UTILITIES), seed=seed)
    for trial in range(max_trials + 1):
        if greedy_solves(learner, env):
            return trial, clock.read()
        learner.trial(env, number=trial + 1)
    return None, clock.read()


def ppo_deterministic_solves(model, env) -> bool:
    obs, _ = env.reset(seed=0)
    state, episode_start = None, np.ones((1,), dtype=bool)
    for _ in range(20):
        action, state = model.predict(
            obs, state=state, episode_start=episode_start, deterministic=True
        )
        obs, reward, terminated, truncated, _ = env.step(int(action))
        episode_start = np.zeros((1,), dtype=bool)
        if terminated or truncated:
            return reward > 0
    return False


def sb3_recurrent_ppo(seed, max_steps):
    """Episodes of RecurrentPPO until its deterministic policy solves Fig. 1."""
    from sb3_contrib import RecurrentPPO
    from stable_baselines3.common.callbacks import BaseCallback

    class UntilSolved(BaseCallback):
        def __init__(self):
            super().__init__()
            self.episodes, self.solved_at, self.stop = 0, None, False
            self.judge = gymnasium.make(ENV_ID)

        def _on_step(self) -> bool:
            self.episodes += int(np.sum(self.locals["dones"]))
            return not self.stop

        def _on_rollout_end(self) -> None:
            if self.solved_at is None and ppo_deterministic_solves(self.model, self.judge):
                self.solved_at, self.stop = self.episodes, True

    clock = Clock()
    env = gymnasium.make(ENV_ID)
    model = RecurrentPPO("MlpLstmPolicy", env, seed=seed, device="cpu", verbose=0)
    callback = UntilSolved()
    model.learn(total_timesteps=max_steps, callback=callback)
    return callback.solved_at, clock.read(), callback.episodes, model.num_timesteps


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--max-trials", type=int, default=100_000,
                        help="the most trials of a tth learner per run")
    parser.add_argument("--max-ppo-steps", type=int, default=500_000,
                        help="the most environment steps of PPO per run")
    parser.add_argument("--json", help="write every run's figures here")
    args = parser.parse_args()
    torch.set_num_threads(1)

    rows = {"RecurrentPPO (sb3-contrib), from scratch": [],
            "tth continual learner, after imitation": [],
            "tth continual learner, from scratch": [],
            "tth Q-learning, from scratch": []}
    names = list(rows)
    for seed in args.seeds:
        solved, (wall, cpu), episodes, steps = sb3_recurrent_ppo(seed, args.max_ppo_steps)
        rows[names[0]].append({"seed": seed, "trials": solved, "seconds": wall, "cpu_seconds": cpu,
                               "episodes_run": episodes, "steps_run": steps})
        for name, run in ((names[1], lambda s: tth_continual(s, True, args.max_trials)),
                          (names[2], lambda s: tth_continual(s, False, args.max_trials)),
                          (names[3], lambda s: tth_q_learning(s, args.max_trials))):
            trials, (wall, cpu) = run(seed)
            rows[name].append({"seed": seed, "trials": trials, "seconds": wall, "cpu_seconds": cpu})
        print(f"seed {seed}: " + "; ".join(f"{n}: {r[-1]['trials']}" for n, r in rows.items()),
              flush=True)

    import sb3_contrib
    import stable_baselines3

    versions = {"python": platform.python_version(), "torch": torch.__version__,
                "stable-baselines3": stable_baselines3.__version__,
                "sb3-contrib": sb3_contrib.__version__, "gymnasium": gymnasium.__version__,
                "numpy": np.__version__, "tth": tth.__version__}
    print(f"\nFig. 1 path task, seeds {args.seeds}; trials until the greedy policy solves "
          f"(- = not within {args.max_trials} trials or {args.max_ppo_steps} PPO steps)")
    print("versions: " + ", ".join(f"{k} {v}" for k, v in versions.items()) + "\n")
    print("| learner | trials per seed | median trials | wall time per seed, s | CPU time per seed, s |")
    print("|---|---|---|---|---|")
    for name, runs in rows.items():
        trials = [r["trials"] for r in runs]
        # Runs that never got there count as more than any number (the book's convention).
        middle = np.median([np.inf if t is None else t for t in trials])
        median = "-" if np.isinf(middle) else f"{middle:g}"
        shown = ", ".join("-" if t is None else str(t) for t in trials)
        wall = ", ".join(f"{r['seconds']:.2f}" for r in runs)
        cpu = ", ".join(f"{r['cpu_seconds']:.2f}" for r in runs)
        print(f"| {name} | {shown} | {median} | {wall} | {cpu} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"versions": versions, "seeds": args.seeds, "runs": rows}, f, indent=1)


if __name__ == "__main__":
    main()
