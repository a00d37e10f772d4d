"""The race as a Gymnasium-style environment (docs/python.md, "Environment").

RaceEnv follows Gymnasium's Env API (and subclasses gymnasium.Env when Gymnasium is installed):

    env = slipstream.RaceEnv(scenario="aichallenge2021-train", lidar=None)
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step([acceleration, steering_angle])

One step is one control tick (50 Hz in the built-in scenarios: 10 physics steps). The action is
what the competition's AckermannControlCommand carried: a longitudinal acceleration request,
m/s², and a front wheel angle, rad (> 0 left), within `action_space` (the car's brakes, drive and
steering travel); a NaN or out-of-range value raises ValueError naming the field.
"""

import numpy as np

from . import _core
from . import scenario as _scenario
from . import spaces

_Base = spaces._gym.Env if spaces.HAVE_GYMNASIUM else object

# The observation's "odometry" entries: base_link in the map frame and its twist in the base frame.
ODOMETRY_FIELDS = tuple(_core.odometry_fields)


def _lidar_arg(lidar):
    if lidar is None or lidar is False:
        return ""
    if lidar is True:
        return "config"
    if isinstance(lidar, str) and lidar:
        return lidar
    raise ValueError(f"lidar = {lidar!r}: expected None, True (the config's) or a preset name")


def _config_arg(config):
    if config is None:
        return ""
    if not isinstance(config, str):
        raise ValueError(f"config = {config!r}: expected a preset name, builtin:NAME or a path")
    return config


def _core_kwargs(scenario, config, lidar, perception, no_npcs, progress_weight, penalty_weight):
    name, yaml = _scenario._args(scenario)
    return dict(scenario=name, yaml=yaml, config=_config_arg(config), lidar=_lidar_arg(lidar),
                perception=bool(perception), no_npcs=bool(no_npcs),
                progress_weight=float(progress_weight), penalty_weight=float(penalty_weight))


def _observation_space(core, batch=None):
    def box(low, high, shape, dtype):
        return spaces.Box(low, high, shape if batch is None else (batch,) + shape, dtype)

    entries = {"odometry": box(-np.inf, np.inf, (6,), np.float64)}
    if core.has_lidar:
        entries["lidar"] = spaces.PointCloud()
    if core.perception:
        entries["lane_counts"] = box(0, np.iinfo(np.int32).max, (3,), np.int32)
        entries["lane_occupied"] = spaces.MultiBinary((3,) if batch is None else (batch, 3))
    return spaces.Dict(entries)


class RaceEnv(_Base):
    """One race of a scenario, stepped by the caller.

    scenario: a built-in name, a scenario file, a slipstream.scenario.Scenario, or "generated"
      (a new generated scenario per reset, drawn from the reset's seed).
    config: a preset ("paper", "slipstream"), builtin:NAME or a config file: the LiDAR preset and
      perception parameters (the stack itself does not drive here; you do).
    lidar: None (no LiDAR, fastest), True (the config's) or a preset (competition, vlp32, os128):
      obs["lidar"] is the newest scan, a structured array (spaces.POINT_DTYPE) viewing the
      simulator's scan without a copy (read-only; it stays valid after later steps).
    perception: the paper's perception on every scan: obs["lane_counts"] and
      obs["lane_occupied"] (outer, center, inner). Needs a LiDAR.
    no_npcs: the scenario without its NPCs (a free lap).
    progress_weight, penalty_weight: the reward, progress_weight per metre of race progress
      less penalty_weight per second of penalty (a contact is 5 s, time off the track counts).

    terminated: the lap is finished; truncated: the scenario's time limit passed. At either,
    info["score"] holds the competition's score (the keys of `slipstream sim --json`).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario="aichallenge2021-train", config=None, lidar=None,
                 perception=False, no_npcs=False, progress_weight=1.0, penalty_weight=40.0):
        self._core = _core.RaceEnv(**_core_kwargs(scenario, config, lidar, perception, no_npcs,
                                                  progress_weight, penalty_weight))
        self.action_space = spaces.Box(self._core.action_low, self._core.action_high, (2,),
                                       np.float64)
        self.observation_space = _observation_space(self._core)
        self.render_mode = None

    def reset(self, seed=None, options=None):
        """Starts a race: with `seed`, the scenario's seed (its noise; for "generated", the
        scenario drawn), else the last seed + 1 (the first time: the scenario's own)."""
        if spaces.HAVE_GYMNASIUM:
            super().reset(seed=seed)
        if options:
            raise ValueError(f"options = {options!r}: RaceEnv.reset takes none")
        return self._core.reset(seed)

    def step(self, action):
        """One control tick: (obs, reward, terminated, truncated, info)."""
        return self._core.step(action)

    @property
    def track(self):
        """The scenario's track (a slipstream.Track)."""
        return self._core.track

    @property
    def control_period(self):
        """s per step."""
        return self._core.control_period

    @property
    def scenario_name(self):
        return self._core.scenario_name

    def close(self):
        pass


class VectorRaceEnv:
    """n RaceEnvs stepped together in C++ threads (the GIL released), with batched arrays in and
    out, in the manner of Gymnasium's VectorEnv with its "next step" autoreset: the step after an
    environment's race ended resets it (its action ignored, reward 0, info["reset"][i] True).
    Environment i is seeded with seed + i and its autoresets advance its seed by n, so that the n
    never race the same episode; each gives what a RaceEnv with its seed would.

    threads: 0 for one per core (at most n). Other arguments as RaceEnv.
    """

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, n, scenario="aichallenge2021-train", config=None, lidar=None,
                 perception=False, no_npcs=False, progress_weight=1.0, penalty_weight=40.0,
                 threads=0):
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"n = {n!r}: must be an integer >= 1")
        self._core = _core.VectorRaceEnv(
            n, threads=int(threads),
            **_core_kwargs(scenario, config, lidar, perception, no_npcs, progress_weight,
                           penalty_weight))
        first = self._core.env(0)
        self.num_envs = n
        self.single_action_space = spaces.Box(first.action_low, first.action_high, (2,),
                                              np.float64)
        self.action_space = spaces.Box(np.tile(first.action_low, (n, 1)),
                                       np.tile(first.action_high, (n, 1)), (n, 2), np.float64)
        self.single_observation_space = _observation_space(first)
        self.observation_space = _observation_space(first, batch=n)

    @property
    def threads(self):
        return self._core.threads

    def reset(self, seed=None, options=None):
        """Resets all: environment i with seed + i (without a seed: each its next)."""
        if options:
            raise ValueError(f"options = {options!r}: VectorRaceEnv.reset takes none")
        return self._core.reset(seed)

    def step(self, actions):
        """actions: (n, 2). Returns (obs, rewards, terminated, truncated, info), batched."""
        return self._core.step(actions)

    def close(self):
        pass
