#include "sightline/daemon/systemd_notifier.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sightline::daemon {
namespace {

// A unix datagram socket standing in for systemd's NOTIFY_SOCKET.
class NotifySocket {
 public:
  NotifySocket() {
    path_ = std::filesystem::temp_directory_path() /
            ("sightline-notify-" + std::to_string(::getpid()) + ".sock");
    std::filesystem::remove(path_);
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof(addr.sun_path), "%s", path_.c_str());
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) fd_ = -1;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
    std::filesystem::remove(path_);
  }
  bool ok() const { return fd_ >= 0; }
  std::string path() const { return path_.string(); }
  std::string receive(int timeout_ms = 2000) {
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, timeout_ms) <= 0) return "<timeout>";
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    return n < 0 ? "<error>" : std::string(buf, static_cast<std::size_t>(n));
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

class SystemdNotifierTest : public ::testing::Test {
 protected:
  void TearDown() override {
    ::unsetenv("NOTIFY_SOCKET");
    ::unsetenv("WATCHDOG_USEC");
    ::unsetenv("WATCHDOG_PID");
  }
};

TEST_F(SystemdNotifierTest, SendsReadyStatusWatchdogAndStopping) {
  NotifySocket sock;
  ASSERT_TRUE(sock.ok());
  ::setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  SystemdNotifier n;
  EXPECT_TRUE(n.active());
  n.ready("running: 84 packets");
  EXPECT_EQ(sock.receive(), "READY=1\nSTATUS=running: 84 packets");
  n.status("PTZ offline\nsecond line");
  EXPECT_EQ(sock.receive(), "STATUS=PTZ offline second line");
  n.watchdog();
  EXPECT_EQ(sock.receive(), "WATCHDOG=1");
  n.stopping("shutting down");
  EXPECT_EQ(sock.receive(), "STOPPING=1\nSTATUS=shutting down");
  EXPECT_EQ(n.messages_sent(), 4U);
  EXPECT_EQ(n.errors(), 0U);
}

TEST_F(SystemdNotifierTest, ReadsTheWatchdogIntervalMeantForThisProcess) {
  ::setenv("WATCHDOG_USEC", "3000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  SystemdNotifier mine;
  ASSERT_TRUE(mine.watchdog_interval().has_value());
  EXPECT_EQ(mine.watchdog_interval()->count(), 3'000'000);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid() + 1).c_str(), 1);
  SystemdNotifier other;  // the interval was meant for another process
  EXPECT_FALSE(other.watchdog_interval().has_value());
}

TEST_F(SystemdNotifierTest, WithoutNotifySocketEverythingIsANoOp) {
  ::unsetenv("NOTIFY_SOCKET");
  SystemdNotifier n;
  EXPECT_FALSE(n.active());
  n.ready("x");
  n.watchdog();
  EXPECT_EQ(n.messages_sent(), 0U);
  EXPECT_EQ(n.errors(), 0U);
}

TEST(WatchdogGate, PetsOnlyWhenTheHeartbeatAdvanced) {
  WatchdogGate gate;
  EXPECT_TRUE(gate.should_pet(5));
  EXPECT_FALSE(gate.should_pet(5));  // loop stalled
  EXPECT_FALSE(gate.should_pet(5));
  EXPECT_TRUE(gate.should_pet(6));
}

}  // namespace
}  // namespace sightline::daemon
