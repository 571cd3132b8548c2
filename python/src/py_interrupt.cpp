#include "py_interrupt.hpp"

#include <chrono>
#include <exception>
#include <future>

#include "py_common.hpp"

namespace orbitank::python {

void RunInterruptible(const std::function<void(const std::atomic<bool>* interrupt)>& work) {
  std::atomic<bool> interrupt{false};
  bool raised = false;
  {
    py::gil_scoped_release release;
    std::future<void> done = std::async(std::launch::async, [&] { work(&interrupt); });
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (raised) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {  // a handler raised (KeyboardInterrupt): stop the work
        raised = true;
        interrupt.store(true);
      }
    }
    done.get();  // rethrows an exception of work (the Python error stays set meanwhile)
  }
  if (raised) throw py::error_already_set();
}

}  // namespace orbitank::python
