// Ctrl-C (SIGINT) and SIGTERM as a flag instead of death, while a guard
// lives: long commands stop cleanly and leave resumable state.
#pragma once

#include <atomic>
#include <csignal>

namespace gc::cli {

class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // Set once a signal arrived.
    static const std::atomic<bool>& requested();

private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

}  // namespace gc::cli
