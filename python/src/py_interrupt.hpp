#pragma once
// Long runs (Plant.run, rollout, run_scenario(s), run_campaign) stay interruptible from Python
// (Ctrl-C, Jupyter's interrupt): the work runs on a helper thread without the GIL while the
// calling thread checks Python's signals every 20 ms; a KeyboardInterrupt sets the flag the
// C++ loops poll, waits for them to stop and is raised.
#include <atomic>
#include <functional>

namespace orbitank::python {

/// Calls work(interrupt) with the GIL released; raises the pending Python exception (e.g.
/// KeyboardInterrupt) after work returned if a signal handler raised one. Exceptions of work
/// are rethrown.
void RunInterruptible(const std::function<void(const std::atomic<bool>* interrupt)>& work);

}  // namespace orbitank::python
