#include "sightline/daemon/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>
#include <string>

namespace sightline::daemon {

SystemdNotifier::SystemdNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  active_ = socket != nullptr && socket[0] != '\0';
  std::uint64_t usec = 0;
  // unset_environment = 0: threads and a reload keep seeing the same values.
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_ = std::chrono::microseconds(usec);
  }
}

void SystemdNotifier::send(std::string_view message) {
  if (!active_) return;
  const std::string text(message);
  const int r = sd_notify(0, text.c_str());
  if (r > 0) {
    ++sent_;
  } else {
    ++errors_;
  }
}

// Status text is one line: a newline would start another assignment in the protocol.
static std::string one_line(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

void SystemdNotifier::ready(std::string_view status) {
  send("READY=1\nSTATUS=" + one_line(status));
}

void SystemdNotifier::status(std::string_view status) {
  send("STATUS=" + one_line(status));
}

void SystemdNotifier::watchdog() {
  send("WATCHDOG=1");
}

void SystemdNotifier::stopping(std::string_view status) {
  send("STOPPING=1\nSTATUS=" + one_line(status));
}

}  // namespace sightline::daemon
