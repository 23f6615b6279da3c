#pragma once
// Internal: runs tasks in forked worker processes (POSIX), for plugins whose solvers allow one
// solve per process at a time (Ipopt with MUMPS: saferpath/ipopt_lock.h).

#include <cstddef>
#include <functional>
#include <string>

namespace saferpath::experiment {

// Forks `workers` processes (>= 1) and runs tasks 0 .. task_count-1 in them, handing the next
// task to whichever worker is idle. A worker computes `work(task)` — a text reply — in its
// own copy of the caller's memory (so nothing it changes reaches the caller), and the caller
// gets every reply through `on_reply(task, reply)`, in the order they arrive, on the calling
// thread. Call it from a process with no other threads running (fork copies only the caller).
//
// Errors: an exception thrown by `work` ends the run with a std::runtime_error carrying its
// message; so does a worker that dies (a crash in a plugin), naming the task (`name_task(task)`,
// or "task N" without it) and the signal.
// On any error, or when `on_reply` throws, every worker is stopped and reaped before the
// exception propagates. Workers end with _exit (no atexit handlers, no stdio flushing of the
// caller's buffers), and receive SIGKILL if the calling process dies. Workers ignore SIGINT
// and SIGTERM (a terminal's Ctrl-C reaches the whole process group): the caller decides.
//
// `stop_requested` (optional) is polled at least every 100 ms: once it returns true, the tasks
// in progress are abandoned (their workers killed and reaped) and the function returns false.
// It returns true when every task was done.
bool run_in_worker_processes(int workers, std::size_t task_count, const std::function<std::string(std::size_t)>& work,
                             const std::function<void(std::size_t, const std::string&)>& on_reply,
                             const std::function<std::string(std::size_t)>& name_task = {},
                             const std::function<bool()>& stop_requested = {});

}  // namespace saferpath::experiment
