"""slipstream for Python: tracks, racelines, races and a Gymnasium-style racing environment.

    import slipstream
    track = slipstream.Track.load()                    # the built-in IMS race map
    line = slipstream.raceline.optimize(track)         # arrays: x, y, speed, ...
    result = slipstream.race("aichallenge2021-train")  # the `race --json` object as a dict
    env = slipstream.RaceEnv()                         # reset(seed) / step(action)

The reference is docs/python.md. Everything runs in the C++ core (`slipstream._core`); bad input
raises ValueError with the same one-line message as the command line.
"""

from . import _core
from ._core import Track
from . import raceline, scenario
from .env import RaceEnv, VectorRaceEnv
from .race import laptime, race

__all__ = ["Track", "raceline", "scenario", "laptime", "race", "RaceEnv", "VectorRaceEnv"]
