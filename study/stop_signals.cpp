#include "stop_signals.hpp"

#include <csignal>

namespace granudamp {

namespace {

std::atomic<bool> stopRequested{false};
std::atomic<int> caughtSignal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

extern "C" void noteStop(int signal) {
  caughtSignal = signal;
  stopRequested = true;
}

}  // namespace

StopSignals::StopSignals()
    : previousTerm_(std::signal(SIGTERM, noteStop)), previousInt_(std::signal(SIGINT, noteStop)) {}

StopSignals::~StopSignals() {
  std::signal(SIGTERM, previousTerm_);
  std::signal(SIGINT, previousInt_);
}

const std::atomic<bool>& StopSignals::requested() { return stopRequested; }
int StopSignals::signal() { return caughtSignal; }
void StopSignals::request(int signal) { noteStop(signal); }

}  // namespace granudamp
