#include "py_support.hpp"

#include <pybind11/eval.h>

#include <chrono>
#include <exception>
#include <future>
#include <thread>

#include "command.hpp"
#include "common/error.hpp"
#include "options.hpp"

namespace gw::python {

namespace py = pybind11;

namespace {

std::string valueText(const std::string& name, const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v);
  if (py::isinstance<py::float_>(v)) return py::repr(v);
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw py::type_error("parameter " + name + ": expected bool, int, float or str, got " +
                       std::string(py::str(py::type::of(v).attr("__name__"))));
}

}  // namespace

void applyParams(ParameterSet& set, const py::object& params) {
  if (params.is_none()) return;
  if (!py::isinstance<py::dict>(params)) throw py::type_error("params must be a dict {name: value}");
  ParameterSet probe = set;  // all or nothing
  for (const auto& [k, v] : params.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw py::type_error("parameter names must be str");
    const std::string name = k.cast<std::string>();
    if (v.is_none()) continue;
    cli::setParameterText(probe, name, valueText(name, v), " (see grasp_workbench.parameters())");
  }
  set = probe;
}

py::dict paramsDict(const ParameterSet& set) {
  py::dict out;
  for (const ParamSpec& s : set.specs()) {
    const ParamValue& v = set.value(s.name);
    std::visit([&](const auto& x) { out[py::str(s.name)] = py::cast(x); }, v);
  }
  return out;
}

void registerErrors(py::module_& m) {
  // An OSError whose str() is the message as grasp-cli prints it ("FILE: problem"): OSError's
  // own str() with a filename set would be "[Errno None] None: 'FILE'".
  py::dict ns;
  ns["__builtins__"] = py::module_::import("builtins");
  ns["__name__"] = "grasp_workbench";
  py::exec(R"(
class InputError(OSError):
    """A file a call could not read or write: `filename` names it, str() says what is wrong."""
    def __init__(self, message, filename=None):
        super().__init__(message)
        self.filename = filename
    def __str__(self):
        return str(self.args[0]) if self.args else ""
    def __reduce__(self):  # pickled whole (Dask sends a worker's errors to the client)
        return (type(self), (str(self), self.filename))
)",
           ns, ns);
  static py::handle input_error = py::object(ns["InputError"]).release();
  m.attr("InputError") = input_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error)(e.what(), e.path());
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const ParameterError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

void runInterruptible(const std::function<void(const std::atomic<bool>& cancel)>& work) {
  std::atomic<bool> cancel{false};
  std::future<void> done = std::async(std::launch::async, [&] { work(cancel); });
  for (;;) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) {
      cancel = true;
      {
        py::gil_scoped_release release;
        done.wait();
      }
      throw py::error_already_set();
    }
  }
  done.get();  // the worker's exception, if any
}

}  // namespace gw::python
