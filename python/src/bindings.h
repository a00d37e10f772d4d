// The pieces of the `slipstream._core` extension module, one per concept; module.cc calls them.
// This is wiring only: every algorithm it exposes lives in src/ and is tested there.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace slipstream::python {

void BindTrack(pybind11::module_& m);     // Track: load, arrays, vectorized Frenet
void BindRaceline(pybind11::module_& m);  // optimize, evaluate, laptime
void BindRace(pybind11::module_& m);      // scenarios, configs, race()
void BindEnv(pybind11::module_& m);       // RaceEnv, VectorRaceEnv, the benchmark loop

/// A config as Python names it: a shipped preset's name ("slipstream") is builtin:NAME; anything
/// else (builtin:NAME, a file, "" for the defaults) is as given.
std::string ConfigFile(const std::string& config);

}  // namespace slipstream::python
