"""Race scenarios: the built-in ones by name, scenario files, and generated "unknown NPC" races
(docs/formats.md, "Scenario files"; docs/simulator.md, "Generated scenarios")."""

from dataclasses import dataclass
from typing import Optional

from . import _core


@dataclass(frozen=True)
class Scenario:
    """A scenario file's text (YAML). `race`, `RaceEnv` and `VectorRaceEnv` take it wherever they
    take a built-in name or a path; its file references resolve from the working directory."""

    yaml: str
    name: str
    seed: Optional[int] = None

    def save(self, path):
        """Writes the scenario file (for `slipstream race --scenario PATH`)."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.yaml)


def generate(seed: int) -> Scenario:
    """The scenario `slipstream scenario generate --seed SEED` writes: five NPCs on the training
    grid of the built-in IMS map with drawn speeds, speed and lane changes. Same seed, same race."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed = {seed!r}: must be an integer >= 0")
    return Scenario(yaml=_core.generate_scenario(seed), name=f"generated:{seed}", seed=seed)


def load(path) -> Scenario:
    """A scenario file, checked (its references resolve from the working directory)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    _core.check_scenario(str(path), text)
    return Scenario(yaml=text, name=str(path))


def builtin() -> list:
    """The built-in scenarios' names."""
    return list(_core.builtin_scenarios())


def _args(scenario):
    """(name, yaml) for the core: a built-in name or path, or a Scenario's text."""
    if isinstance(scenario, Scenario):
        return scenario.name, scenario.yaml
    if isinstance(scenario, str):
        return scenario, ""
    if hasattr(scenario, "__fspath__"):
        return str(scenario), ""
    raise ValueError(f"scenario = {scenario!r}: expected a built-in name, a path or a Scenario")
