"""Races: the stack's, as `slipstream race --json` reports them, or your own driver's."""

import json

from . import _core
from . import raceline as _raceline
from . import scenario as _scenario
from .env import RaceEnv, _config_arg


def race(scenario="aichallenge2021-train", config=None, *, sets=(), no_npcs=False, cache=None,
         driver=None, lidar=None):
    """Races a scenario and returns the result as a dict.

    Without `driver`: the stack (config: a preset such as "paper" or "slipstream", builtin:NAME
    or a config file; `sets`: "PATH=VALUE" keys as `--set`) races beside its free lap, and the dict
    has the keys and values of `slipstream race --json` (docs/formats.md).

    With `driver`, a callable obs -> action (acceleration m/s², steering rad) called every control
    tick with RaceEnv's observation: your driver races the scenario, and the dict is the score
    (the keys of `slipstream sim --json`'s score) with "scenario", "driver" and "simTime".
    """
    name, yaml = _scenario._args(scenario)
    if driver is None:
        if lidar is not None:
            raise ValueError("lidar: the stack races with its config's LiDAR (sets=['lidar=PRESET'])")
        sets = [sets] if isinstance(sets, str) else list(sets)
        return json.loads(_core.race_json(name, yaml, _config_arg(config), sets, no_npcs,
                                          cache or ""))
    env = RaceEnv(scenario, config=config, lidar=lidar, no_npcs=no_npcs)
    obs, info = env.reset()
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(driver(obs))
        done = terminated or truncated
    result = dict(info["score"])
    result.update({"scenario": env.scenario_name, "driver": "python", "simTime": info["time"]})
    return result


def laptime(track, line, **options) -> float:
    """The lap time of a closed line ((n, 2) points or a raceline.Line) with the speed profile of
    `slipstream laptime` (options as raceline.evaluate)."""
    return _raceline.evaluate(track, line, **options).lap_time
