#include "sightline/daemon/signal_waiter.hpp"

#include <pthread.h>

#include <cerrno>
#include <ctime>

namespace sightline::daemon {

SignalWaiter::SignalWaiter() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGTERM);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set_, &previous_);
}

SignalWaiter::~SignalWaiter() {
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

SignalEvent SignalWaiter::wait_for(std::chrono::milliseconds timeout) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  siginfo_t info{};
  int sig = -1;
  do {
    sig = sigtimedwait(&set_, &info, &ts);
  } while (sig < 0 && errno == EINTR);
  if (sig < 0) return SignalEvent::kNone;
  last_signal_ = sig;
  return sig == SIGHUP ? SignalEvent::kReload : SignalEvent::kShutdown;
}

}  // namespace sightline::daemon
