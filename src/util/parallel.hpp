#pragma once
// Work spread over the cores: each thread takes the next index until none is left. Results go
// into slots by index, so their order does not depend on the threads' timing.
#include <cstddef>
#include <functional>

namespace toptrace {

// One per core (std::thread::hardware_concurrency), at least 1.
unsigned default_threads();

// Runs body(i) for every i in [0, n) on min(threads, n) threads (0: default_threads()) and
// returns when all are done. An exception from body stops the remaining indices from starting
// and the first one is rethrown after every thread has joined.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace toptrace
