// The host's interruption functions (apps/io/interruption.hpp) inside the Python package. Python owns
// SIGINT: its handler raises KeyboardInterrupt. A run asks at every step boundary whether a signal arrived,
// by running Python's pending signal handlers with the GIL held; an exception they raise is kept, the run
// stops there as interrupted (the plant released, the log closed), and the binding raises the exception
// once the run has returned (python/python_interruption.hpp).

#include "python/python_interruption.hpp"

#include <Python.h>
#include <signal.h>

#include <atomic>

#include "apps/io/interruption.hpp"

namespace stylet {
namespace {

std::atomic<int> g_signal{0};
PyObject *g_type = nullptr, *g_value = nullptr, *g_traceback = nullptr;  // the kept exception (GIL held)

}  // namespace

void installInterruptionHandlers() {}  // Python's handlers stay
void makeInterruptionImmediate() {}

bool interruptionRequested() {
  if (g_signal.load() != 0) return true;
  if (!Py_IsInitialized()) return false;
  const PyGILState_STATE gil = PyGILState_Ensure();
  if (PyErr_CheckSignals() != 0 && !g_type) {
    PyErr_Fetch(&g_type, &g_value, &g_traceback);
    g_signal.store(SIGINT);
  }
  PyGILState_Release(gil);
  return g_signal.load() != 0;
}

int interruptionExitCode() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

const char* interruptionText() { return "interrupted by SIGINT (KeyboardInterrupt)"; }

bool restorePythonInterruption() {
  if (g_signal.exchange(0) == 0) return false;
  if (g_type) {
    PyErr_Restore(g_type, g_value, g_traceback);
  } else {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
  }
  g_type = g_value = g_traceback = nullptr;
  return true;
}

}  // namespace stylet
