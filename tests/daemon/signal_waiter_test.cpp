#include "sightline/daemon/signal_waiter.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace sightline::daemon {
namespace {

using std::chrono::milliseconds;

TEST(SignalWaiter, TimesOutWithNoSignal) {
  SignalWaiter waiter;
  EXPECT_EQ(waiter.wait_for(milliseconds(20)), SignalEvent::kNone);
}

TEST(SignalWaiter, HangupMeansReloadAndTermMeansShutdown) {
  SignalWaiter waiter;
  ASSERT_EQ(::kill(::getpid(), SIGHUP), 0);
  EXPECT_EQ(waiter.wait_for(milliseconds(1000)), SignalEvent::kReload);
  EXPECT_EQ(waiter.last_signal(), SIGHUP);
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
  EXPECT_EQ(waiter.wait_for(milliseconds(1000)), SignalEvent::kShutdown);
  ASSERT_EQ(::kill(::getpid(), SIGINT), 0);
  EXPECT_EQ(waiter.wait_for(milliseconds(1000)), SignalEvent::kShutdown);
  EXPECT_EQ(waiter.last_signal(), SIGINT);
}

// A signal sent to the process while another thread (which inherited the mask) runs is still
// collected by the waiting thread, not delivered asynchronously to the worker.
TEST(SignalWaiter, WorkerThreadsInheritTheMask) {
  SignalWaiter waiter;
  RunState state;
  std::thread worker([&] {
    while (!state.stopping()) std::this_thread::sleep_for(milliseconds(1));
  });
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
  const SignalEvent e = waiter.wait_for(milliseconds(1000));
  state.request_stop();
  worker.join();
  EXPECT_EQ(e, SignalEvent::kShutdown);
}

TEST(RunState, ReloadBumpsTheGeneration) {
  RunState s;
  EXPECT_EQ(s.reload_generation.load(), 0U);
  s.request_reload();
  s.request_reload();
  EXPECT_EQ(s.reload_generation.load(), 2U);
  EXPECT_FALSE(s.stopping());
  s.request_stop();
  EXPECT_TRUE(s.stopping());
}

}  // namespace
}  // namespace sightline::daemon
