#include "sightline/daemon/rt_setup.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>
#include <vector>

namespace sightline::daemon {
namespace {

TEST(RtSetup, PinsTheThreadToTheConfiguredCpu) {
  std::thread t([] {
    const RtOutcome out = apply_to_current_thread({"rt-test", 0, {0}});
    EXPECT_TRUE(out.affinity_applied);
    EXPECT_TRUE(out.warnings.empty());
    cpu_set_t set;
    CPU_ZERO(&set);
    ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof(set), &set), 0);
    EXPECT_EQ(CPU_COUNT(&set), 1);
    EXPECT_TRUE(CPU_ISSET(0, &set));
    char name[16] = {};
    pthread_getname_np(pthread_self(), name, sizeof(name));
    EXPECT_STREQ(name, "rt-test");
  });
  t.join();
}

TEST(RtSetup, ANonexistentCpuIsAWarningNotAFailure) {
  std::thread t([] {
    const RtOutcome out = apply_to_current_thread({"x", 0, {100000}});
    EXPECT_FALSE(out.affinity_applied);
    ASSERT_EQ(out.warnings.size(), 1U);
    EXPECT_NE(out.warnings[0].find("100000"), std::string::npos);
  });
  t.join();
}

// Whatever this process may do, the outcome must match what the kernel actually applied.
TEST(RtSetup, FifoOutcomeMatchesTheKernelsView) {
  std::thread t([] {
    const RtOutcome out = apply_to_current_thread({"fifo", 10, {}});
    int policy = -1;
    sched_param param{};
    ASSERT_EQ(pthread_getschedparam(pthread_self(), &policy, &param), 0);
    if (out.fifo_applied) {
      EXPECT_EQ(policy, SCHED_FIFO);
      EXPECT_EQ(param.sched_priority, 10);
      EXPECT_TRUE(out.warnings.empty());
    } else {
      EXPECT_EQ(policy, SCHED_OTHER);
      ASSERT_EQ(out.warnings.size(), 1U);
      EXPECT_NE(out.warnings[0].find("CAP_SYS_NICE"), std::string::npos);
    }
  });
  t.join();
}

// Without privilege (no RT rlimit, and as an unprivileged user when we are root) SCHED_FIFO is
// refused: the call must warn and the thread must keep running normally. Run in a child so
// the test process keeps its own credentials.
TEST(RtSetup, WithoutPrivilegeItWarnsAndContinues) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit zero{0, 0};
    ::setrlimit(RLIMIT_RTPRIO, &zero);
    ::setrlimit(RLIMIT_MEMLOCK, &zero);
    if (::getuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(10);
    const RtOutcome out = apply_to_current_thread({"unpriv", 20, {}});
    if (out.fifo_applied) ::_exit(11);
    if (out.warnings.size() != 1 || out.warnings[0].find("SCHED_FIFO") == std::string::npos) {
      ::_exit(12);
    }
    const std::string mem = lock_all_memory();
    if (mem.empty()) ::_exit(13);  // mlockall must not succeed with RLIMIT_MEMLOCK 0
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "child failed at step " << WEXITSTATUS(status);
}

TEST(RtSetup, PrefaultTouchesEveryPageWithoutChangingContents) {
  std::vector<unsigned char> buf(1 << 20, 0x5A);
  prefault(buf.data(), buf.size());
  for (std::size_t i = 0; i < buf.size(); i += 4096) ASSERT_EQ(buf[i], 0x5A);
  prefault_stack(64 * 1024);  // must not crash
}

}  // namespace
}  // namespace sightline::daemon
