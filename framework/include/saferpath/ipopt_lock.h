#pragma once
// One lock for every Ipopt solve in the process.

#include <mutex>

namespace saferpath {

// Ipopt's linear solver in Debian, sequential MUMPS, is not thread-safe: two Ipopt solves
// running at once in one process (parallel trials, two pipelines) corrupt its state and crash
// (seen here: a segmentation fault in the ablation with --jobs 2). Every plugin that calls
// Ipopt holds this lock for the whole OptimizeTNLP call. It lives in the core library, so all
// plugin libraries share the one instance. Time spent waiting for it is not solver time:
// measure the solve inside the lock.
std::mutex& ipopt_mutex();

}  // namespace saferpath
