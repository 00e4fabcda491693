#pragma once
// What every function of the Python module needs: parameters from a dict with the CLI's
// checks and messages, the C++ errors as Python exceptions, and long calls run without
// the GIL and stoppable with Ctrl-C.
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>

#include "common/parameters.hpp"

namespace gw::python {

/// Applies `params` ({name: value}; None = no change) to `set` as `grasp-cli --param
/// name=value` does (cli::setParameterText): bool -> "true"/"false", int and float -> their
/// shortest text, str as is. A bad value raises ValueError with the CLI's message
/// ("parameter alpha_deg = 500 is out of range [90, 180] deg"), an unknown name
/// ValueError("unknown parameter 'x' (see grasp_workbench.parameters())"), a value of
/// another type TypeError.
void applyParams(ParameterSet& set, const pybind11::object& params);

/// {name: value} of every parameter of `set`.
pybind11::dict paramsDict(const ParameterSet& set);

/// gw::InputError -> grasp_workbench.InputError, an OSError (filename = the file, str() the
/// message as grasp-cli prints it), ParameterError and the CLI's
/// UsageError -> ValueError, other gw::Error -> RuntimeError.
void registerErrors(pybind11::module_& m);

/// Runs work(cancel) on a worker thread with the GIL released. Every 50 ms the calling
/// thread takes the GIL and runs the signal handlers: when one raised (KeyboardInterrupt on
/// Ctrl-C) `cancel` is set, the worker is awaited and the exception propagates. The
/// worker's own exception propagates too.
void runInterruptible(const std::function<void(const std::atomic<bool>& cancel)>& work);

}  // namespace gw::python
