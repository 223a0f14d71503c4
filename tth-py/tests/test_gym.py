"""The Gymnasium environments: registered, passing Gymnasium's checker, deterministic from a
seed, and the tasks they claim to be."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tth

IDS = ["tth.gym.PathTask-v0", "tth.gym.KheperaMaze-v0"]
ACTIONS = ("move_forward", "turn_left", "turn_right", "stop")
FIG1_ACTIONS = [0, 2, 2, 2, 1, 1, 3]  # the teacher's seven events (data/tasks/fig1.json)


@pytest.fixture(scope="module", params=IDS)
def env_id(request):
    return request.param


def test_check_env_passes(env_id):
    env = gymnasium.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    assert env.observation_space == gymnasium.spaces.Box(0.0, 1.0, (4,), np.float32)
    assert env.action_space == gymnasium.spaces.Discrete(4)
    assert env.unwrapped.action_names == ACTIONS


def rollout(env_id, seed, steps=60, **options):
    """A random policy from `seed`: the environment and the action space seeded with it; the
    episode restarts (unseeded, continuing the stream) whenever it ends."""
    env = gymnasium.make(env_id, **options)
    env.action_space.seed(seed)
    obs, info = env.reset(seed=seed)
    trace = [("reset", obs.tolist(), info["sensation"])]
    for _ in range(steps):
        action = int(env.action_space.sample())
        obs, reward, terminated, truncated, info = env.step(action)
        trace.append((action, obs.tolist(), reward, terminated, truncated))
        if terminated or truncated:
            obs, info = env.reset()
            trace.append(("reset", obs.tolist(), info["sensation"]))
    return trace


def test_random_rollout_is_reproducible_from_its_seed(env_id):
    first, again, other = rollout(env_id, 7), rollout(env_id, 7), rollout(env_id, 8)
    assert first == again
    assert [t[0] for t in first] != [t[0] for t in other]  # another seed, other actions
    assert sum(1 for t in first if t[0] == "reset") > 1  # episodes ended and restarted


def test_path_task_pays_the_teacher_and_ends_a_wrong_turn():
    env = gymnasium.make("tth.gym.PathTask-v0")
    obs, info = env.reset(seed=0)
    assert info["sensation"] == "no_light"
    for k, a in enumerate(FIG1_ACTIONS):
        obs, reward, terminated, truncated, info = env.step(a)
        last = k + 1 == len(FIG1_ACTIONS)
        assert (reward, terminated, truncated) == ((1.0 if last else 0.0), last, False)
    env.reset()
    obs, reward, terminated, _, _ = env.step(3)  # stop at the start: lost
    assert (reward, terminated) == (0.0, True) and not obs.any()
    inputs, targets = env.unwrapped.demonstration()
    assert targets.argmax(axis=1).tolist() == FIG1_ACTIONS
    assert inputs.shape == (7, 4)


def test_path_task_from_a_maze_text_and_its_errors(root, tmp_path):
    maze = (root / "mazes" / "fig5.maze").read_text()
    env = gymnasium.make("tth.gym.PathTask-v0", task_text=maze)
    inputs, targets = env.unwrapped.demonstration()
    assert len(targets) == 8  # Fig. 5: the goal moved, one more turn
    task_file = tmp_path / "fig5.maze"
    task_file.write_text(maze)
    from_file = gymnasium.make("tth.gym.PathTask-v0", task=task_file)
    np.testing.assert_array_equal(from_file.unwrapped.demonstration()[1], targets)
    with pytest.raises(tth.InputError, match=r"^task_text:3:"):
        gymnasium.make("tth.gym.PathTask-v0", task_text="name = x\n---\n#X#\n")
    with pytest.raises(tth.EnvError, match="outside the action space"):
        env.reset(seed=0)
        env.unwrapped._core.step(4)


def test_khepera_robot_follows_the_teachers_path_to_the_goal(root):
    """The simulated robot, perceiving with its trained light classifier, meets the seven
    events of Fig. 1 and earns the reward by the teacher's actions, for several noise seeds."""
    env = gymnasium.make(
        "tth.gym.KheperaMaze-v0", maze=root / "mazes" / "fig1.maze"
    )
    sensations = ["no_light", "light_left", "no_light", "light_left", "light_right",
                  "no_light", "light_ahead"]
    for seed in range(3):
        obs, info = env.reset(seed=seed)
        seen = [info["sensation"]]
        for a in FIG1_ACTIONS:
            obs, reward, terminated, truncated, info = env.step(a)
            seen.append(info["sensation"])
        assert (reward, terminated, truncated) == (1.0, True, False), seed
        assert seen[:-1] == sensations, seed
    # A wrong reaction at the first corner does not reach the goal.
    env.reset(seed=0)
    env.step(0)
    _, reward, terminated, truncated, _ = env.step(1)  # turn left into the lamp's wall
    assert reward == 0.0 and (terminated or truncated)
