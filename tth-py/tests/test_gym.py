"""The Gymnasium environments: registered, passing Gymnasium's checker, deterministic from a
seed, and the tasks they claim to be."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tth

IDS = ["tth.gym.PathTask-v0", "tth.gym.KheperaMaze-v0", "tth.gym.CheeseMaze-v0",
       "tth.gym.TMaze-v0", "tth.gym.Tiger-v0"]
ACTIONS = ("move_forward", "turn_left", "turn_right", "stop")
COMPASS = ("north", "east", "south", "west")
#: Each environment's observation size, actions, start states and registered episode limit.
SHAPES = {
    "tth.gym.PathTask-v0": (4, ACTIONS, 7, 100),  # Fig. 1: seven decision points
    "tth.gym.KheperaMaze-v0": (4, ACTIONS, 7, 100),  # the paper rule's 100 decisions
    "tth.gym.CheeseMaze-v0": (7, COMPASS, 10, 100),
    "tth.gym.TMaze-v0": (4, COMPASS, 2, 44),
    "tth.gym.Tiger-v0": (3, ("listen", "open-left", "open-right"), 2, 50),
}
FIG1_ACTIONS = [0, 2, 2, 2, 1, 1, 3]  # the teacher's seven events (data/tasks/fig1.json)


@pytest.fixture(scope="module", params=IDS)
def env_id(request):
    return request.param


def test_check_env_passes(env_id):
    env = gymnasium.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    size, actions, starts, limit = SHAPES[env_id]
    assert env.observation_space == gymnasium.spaces.Box(0.0, 1.0, (size,), np.float32)
    assert env.action_space == gymnasium.spaces.Discrete(len(actions))
    assert env.unwrapped.action_names == actions
    assert len(env.unwrapped.observation_names) == size
    assert env.unwrapped.start_states == starts
    assert env.spec.max_episode_steps == limit


def rollout(env_id, seed, steps=150, **options):
    """A random policy from `seed`: the environment and the action space seeded with it; the
    episode restarts (unseeded, continuing the stream) whenever it ends."""
    env = gymnasium.make(env_id, **options)
    env.action_space.seed(seed)
    obs, info = env.reset(seed=seed)
    assert info["is_success"] is False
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
        assert info["is_success"] is last
    assert info["sensation"] == "light_ahead"  # the goal's lamp, not all zeros
    env.reset()
    obs, reward, terminated, _, info = env.step(3)  # stop at the start: lost
    # Lost at the start: the observation is the start's, the last the agent really had.
    assert (reward, terminated) == (0.0, True)
    assert info["sensation"] == "no_light" and obs.tolist() == [1.0, 0.0, 0.0, 0.0]
    assert info["is_success"] is False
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
    # A wrong reaction at the first corner (turn left into the lamp's wall): under the paper's
    # rule, the default, it is lived through and the next decision is taken facing the wall;
    # under `no-progress` it ends the trial unrewarded.
    env.reset(seed=0)
    env.step(0)
    _, reward, terminated, truncated, _ = env.step(1)
    assert (reward, terminated, truncated) == (0.0, False, False)
    old_rule = gymnasium.make(
        "tth.gym.KheperaMaze-v0", maze=root / "mazes" / "fig1.maze", trial_rule="no-progress"
    )
    old_rule.reset(seed=0)
    old_rule.step(0)
    _, reward, terminated, truncated, _ = old_rule.step(1)
    assert reward == 0.0 and (terminated or truncated)


def test_every_start_state_through_options_and_no_other():
    for env_id in IDS:
        env = gymnasium.make(env_id)
        starts = env.unwrapped.start_states
        firsts = set()
        for k in range(starts):
            obs, _ = env.reset(seed=0, options={"start": k})
            firsts.add(tuple(obs))
        with pytest.raises(tth.EnvError, match=f"has {starts}"):
            env.reset(options={"start": starts})
        with pytest.raises(tth.ArgumentError):
            env.reset(options={"start": 1.5})
        with pytest.raises(tth.ArgumentError, match="unknown reset options"):
            env.reset(options={"begin": 0})
        if env_id == "tth.gym.CheeseMaze-v0":
            assert len(firsts) == 6  # ten cells, six wall configurations
        if env_id in ("tth.gym.TMaze-v0",):
            assert len(firsts) == 2  # the signal up, the signal down


def test_the_seed_draws_the_start_where_the_start_is_random():
    """The hidden-state tasks draw their start state from the seed: every start comes up, the
    same seed gives the same starts."""
    for env_id, observed in (("tth.gym.CheeseMaze-v0", 6), ("tth.gym.TMaze-v0", 2)):
        env = gymnasium.make(env_id)
        seen = [tuple(env.reset(seed=s)[0]) for s in range(40)]
        assert len(set(seen)) == observed
        assert seen == [tuple(env.reset(seed=s)[0]) for s in range(40)]


def test_the_seed_draws_what_the_tiger_hears():
    env = gymnasium.make("tth.gym.Tiger-v0")

    def heard(seed):
        env.reset(seed=seed, options={"start": 0})  # the tiger behind the left door
        return [env.step(0)[4]["sensation"] for _ in range(20)]

    assert heard(3) == heard(3)
    assert heard(3) != heard(4)
    left = sum(h == "hear-left" for s in range(50) for h in heard(s))
    assert 0.80 < left / 1000 < 0.90  # 85 % accurate


def test_the_path_task_has_nothing_random_and_its_seed_changes_nothing():
    env = gymnasium.make("tth.gym.PathTask-v0")
    traces = []
    for seed in (0, 1, 99):
        obs, _ = env.reset(seed=seed)
        traces.append([obs.tolist()] + [env.step(a)[0].tolist() for a in FIG1_ACTIONS])
    assert traces[0] == traces[1] == traces[2]


def test_successes_of_the_hidden_state_tasks():
    # T-maze of length 3, signal up (start 0): three moves east, then north.
    env = gymnasium.make("tth.gym.TMaze-v0", length=3)
    assert env.spec.max_episode_steps == 16 and env.spec.kwargs["length"] == 3
    env.reset(seed=0, options={"start": 0})
    for _ in range(3):
        obs, reward, terminated, _, info = env.step(1)
    assert info["sensation"] == "junction" and not terminated
    obs, reward, terminated, _, info = env.step(0)
    assert (reward, terminated, info["is_success"]) == (4.0, True, True)
    assert info["sensation"] == "junction"  # the last real observation
    env.reset(seed=0, options={"start": 1})  # signal down: north is wrong
    for _ in range(3):
        env.step(1)
    _, reward, terminated, _, info = env.step(0)
    assert (reward, terminated, info["is_success"]) == (-0.1, True, False)
    # The cheese: from the middle column's top (start 6 of the ten, row 1 column 2), one move
    # south.
    env = gymnasium.make("tth.gym.CheeseMaze-v0")
    names = env.unwrapped.observation_names
    assert names[-1] == "cheese" and len(set(names)) == 7
    obs, _ = env.reset(options={"start": 6})
    _, reward, terminated, _, info = env.step(2)
    assert (reward, terminated, info["is_success"]) == (1.0, True, True)
    # The Tiger: opening the treasure's door succeeds, the tiger's fails.
    env = gymnasium.make("tth.gym.Tiger-v0")
    env.reset(seed=0, options={"start": 0})  # the tiger left
    _, reward, terminated, _, info = env.step(2)
    assert (reward, terminated, info["is_success"]) == (10.0, True, True)
    env.reset(seed=0, options={"start": 0})
    _, reward, terminated, _, info = env.step(1)
    assert (reward, terminated, info["is_success"]) == (-100.0, True, False)


def test_episode_limits_agree_with_the_tasks_own_truncation():
    for env_id, kwargs, limit, action in (
        ("tth.gym.TMaze-v0", {"length": 40}, 164, 3),  # west at the start: bumps
        ("tth.gym.Tiger-v0", {"max_steps": 5}, 5, 0),  # listen for ever
        ("tth.gym.CheeseMaze-v0", {}, 100, 0),  # north from the top row: bumps
        ("tth.gym.KheperaMaze-v0", {"max_decisions": 3, "noise": False}, 3, 1),
    ):
        env = gymnasium.make(env_id, **kwargs)
        assert env.spec.max_episode_steps == limit, env_id
        env.reset(seed=0, options={"start": 0})
        steps, truncated, terminated = 0, False, False
        while not (truncated or terminated):
            _, _, terminated, truncated, _ = env.step(action)
            steps += 1
        if env_id != "tth.gym.KheperaMaze-v0":
            assert (steps, truncated, terminated) == (limit, True, False), env_id
        else:
            assert steps <= limit


def test_tmaze_length_is_checked():
    with pytest.raises(tth.ConfigError, match="length must be 1 to 1000"):
        gymnasium.make("tth.gym.TMaze-v0", length=0)
    with pytest.raises(tth.ArgumentError):
        gymnasium.make("tth.gym.TMaze-v0", length="10")


@pytest.mark.parametrize(
    "env_id, kwargs",
    [
        ("tth.gym.TMaze-v0", {"length": 1}),
        ("tth.gym.TMaze-v0", {"length": 40}),
        ("tth.gym.TMaze-v0", {"length": 70}),
        ("tth.gym.TMaze-v0", {"length": 1000}),
        ("tth.gym.TMaze-v0", {"length": 40, "max_steps": 60}),
        ("tth.gym.CheeseMaze-v0", {"max_steps": 7}),
        ("tth.gym.Tiger-v0", {"max_steps": 3}),
        ("tth.gym.PathTask-v0", {"trial_rule": "paper"}),
        ("tth.gym.PathTask-v0", {"trial_rule": "no-progress"}),
    ],
)
def test_check_env_passes_with_the_keywords_the_peers_use(env_id, kwargs):
    # What the registrations are used with (the T-maze of length N, the budgets, the rules),
    # not only their defaults, passes Gymnasium's own checker.
    env = gymnasium.make(env_id, **kwargs)
    check_env(env.unwrapped, skip_render_check=True)
    for key, value in kwargs.items():
        assert env.spec.kwargs[key] == value


@pytest.mark.parametrize("length", [40, 70])
def test_the_tmaze_of_length_n_is_n_moves_east_then_the_signal_s_turn(length):
    env = gymnasium.make("tth.gym.TMaze-v0", length=length)
    assert env.spec.max_episode_steps == 4 * (length + 1)
    first = []
    for start, turn in ((0, 0), (1, 2)):  # the signal up: north; down: south
        obs, info = env.reset(seed=start, options={"start": start})
        first.append(obs.tolist())
        for step in range(length):
            obs, reward, terminated, truncated, info = env.step(1)
            assert not (terminated or truncated), (start, step)
        assert info["sensation"] == "junction"
        _, reward, terminated, _, info = env.step(turn)
        assert (reward, terminated, info["is_success"]) == (4.0, True, True)
        assert info["decisions"] == length + 1
    assert first[0] != first[1], "the two starts show different signals"
    # One step short of the junction, a turn is a bump, not the end.
    env.reset(seed=0, options={"start": 0})
    for _ in range(length - 1):
        env.step(1)
    _, _, terminated, _, info = env.step(0)
    assert not terminated and info["sensation"] != "junction"
