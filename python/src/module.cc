// `slipstream._core`: the C++ library for Python (python/slipstream/ is the package users import).
#include <pybind11/pybind11.h>

#include "common/input_error.h"
#include "python/src/bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "slipstream's C++ core; import slipstream, not this";
  // Bad input is the user's: ValueError with the CLI's one-line message.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const slipstream::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  slipstream::python::BindTrack(m);
  slipstream::python::BindRaceline(m);
  slipstream::python::BindRace(m);
  slipstream::python::BindEnv(m);
}
