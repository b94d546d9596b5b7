#include "sightline/daemon/statsd_board.hpp"

#include <charconv>

namespace sightline::daemon {

int StatsdBoard::ingest(std::string_view datagram) {
  ++datagrams_;
  int accepted = 0;
  while (!datagram.empty()) {
    const auto nl = datagram.find('\n');
    const std::string_view line = datagram.substr(0, nl);
    datagram = nl == std::string_view::npos ? std::string_view{} : datagram.substr(nl + 1);
    if (line.empty()) continue;
    if (ingest_line(line)) {
      ++accepted;
    } else {
      ++malformed_;
    }
  }
  return accepted;
}

bool StatsdBoard::ingest_line(std::string_view line) {
  const auto colon = line.find(':');
  const auto bar = line.find('|');
  if (colon == std::string_view::npos || bar == std::string_view::npos || colon == 0 ||
      bar < colon) {
    return false;
  }
  const std::string_view name = line.substr(0, colon);
  const std::string_view value_text = line.substr(colon + 1, bar - colon - 1);
  std::string_view rest = line.substr(bar + 1);
  const auto next_bar = rest.find('|');
  const std::string_view type = rest.substr(0, next_bar);
  std::string_view tags;
  double rate = 1.0;
  while (next_bar != std::string_view::npos && !rest.empty()) {
    const auto b = rest.find('|');
    if (b == std::string_view::npos) break;
    rest = rest.substr(b + 1);
    const std::string_view field = rest.substr(0, rest.find('|'));
    if (!field.empty() && field[0] == '#') tags = field.substr(1);
    if (!field.empty() && field[0] == '@') {
      auto [p, ec] = std::from_chars(field.data() + 1, field.data() + field.size(), rate);
      if (ec != std::errc() || rate <= 0.0 || rate > 1.0) return false;
    }
  }
  double value = 0.0;
  auto [p, ec] = std::from_chars(value_text.data(), value_text.data() + value_text.size(), value);
  if (ec != std::errc() || p != value_text.data() + value_text.size()) return false;
  char kind = 0;
  if (type == "c") kind = 'c';
  if (type == "g") kind = 'g';
  if (type == "ms") kind = 'm';
  if (type == "h") kind = 'h';
  if (kind == 0) return false;
  std::string key(name);
  if (!tags.empty()) key.append("{").append(tags).append("}");
  BoardEntry& e = entries_[key];
  e.type = kind;
  ++e.updates;
  if (kind == 'c') {
    e.last_delta = value / rate;
    e.value += e.last_delta;
  } else {
    e.value = value;
  }
  return true;
}

}  // namespace sightline::daemon
