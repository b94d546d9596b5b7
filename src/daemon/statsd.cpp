#include "sightline/daemon/statsd.hpp"

#include <fmt/format.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace sightline::daemon {

StatsdBatcher::StatsdBatcher(std::string prefix, std::string common_tags,
                             std::size_t datagram_limit_bytes)
    : prefix_(sanitize_name(prefix)),
      common_tags_(std::move(common_tags)),
      limit_(datagram_limit_bytes) {
  current_.reserve(limit_);
}

std::string StatsdBatcher::sanitize_name(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.';
    if (!ok) c = '_';
  }
  return out;
}

void StatsdBatcher::counter(std::string_view name, std::int64_t delta, std::string_view tags) {
  add_line(name, fmt::format("{}", delta), "c", tags);
}

// Fixed notation: some StatsD servers do not parse exponents.
static std::string format_value(double value) {
  if (!std::isfinite(value)) value = 0.0;
  std::string s = fmt::format("{:.3f}", value);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

void StatsdBatcher::gauge(std::string_view name, double value, std::string_view tags) {
  // A leading '-' would mean "decrement" to a StatsD server; health gauges are never negative,
  // so clamp rather than send a relative change by accident.
  add_line(name, format_value(value < 0.0 ? 0.0 : value), "g", tags);
}

void StatsdBatcher::timing_ms(std::string_view name, double milliseconds, std::string_view tags) {
  add_line(name, format_value(milliseconds < 0.0 ? 0.0 : milliseconds), "ms", tags);
}

void StatsdBatcher::add_line(std::string_view name, std::string_view value, std::string_view type,
                             std::string_view tags) {
  std::string line;
  line.reserve(128);
  if (!prefix_.empty()) line.append(prefix_).push_back('.');
  line.append(sanitize_name(name)).append(":").append(value).append("|").append(type);
  if (!common_tags_.empty() || !tags.empty()) {
    line.append("|#").append(common_tags_);
    if (!common_tags_.empty() && !tags.empty()) line.push_back(',');
    line.append(tags);
  }
  if (line.size() >= limit_) {
    ++oversized_lines_;
    return;
  }
  const std::size_t needed = current_.empty() ? line.size() : current_.size() + 1 + line.size();
  if (needed >= limit_) {
    done_.push_back(std::move(current_));
    current_.clear();
    current_.reserve(limit_);
  }
  if (!current_.empty()) current_.push_back('\n');
  current_.append(line);
}

std::vector<std::string> StatsdBatcher::take_datagrams() {
  if (!current_.empty()) done_.push_back(std::move(current_));
  current_.clear();
  current_.reserve(limit_);
  std::vector<std::string> out;
  out.swap(done_);
  return out;
}

struct StatsdSender::Impl {
  boost::asio::io_context io;
  boost::asio::ip::udp::socket socket{io};
  boost::asio::ip::udp::endpoint destination;
};

StatsdSender::StatsdSender(const std::string& host, std::uint16_t port)
    : impl_(std::make_unique<Impl>()) {
  boost::system::error_code ec;
  boost::asio::ip::udp::resolver resolver(impl_->io);
  auto results = resolver.resolve(host, std::to_string(port), ec);
  if (ec || results.empty()) {
    throw std::runtime_error(fmt::format("metrics address {}:{} does not resolve: {}", host, port,
                                         ec ? ec.message() : "no address"));
  }
  impl_->destination = *results.begin();
  impl_->socket.open(impl_->destination.protocol(), ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("cannot open a UDP socket for metrics to {}:{}: {}", host, port, ec.message()));
  }
}

StatsdSender::~StatsdSender() = default;

std::size_t StatsdSender::send(const std::vector<std::string>& datagrams) {
  std::size_t n = 0;
  for (const std::string& d : datagrams) {
    boost::system::error_code ec;
    impl_->socket.send_to(boost::asio::buffer(d), impl_->destination, 0, ec);
    if (ec) {
      ++errors_;
    } else {
      ++sent_;
      ++n;
    }
  }
  return n;
}

HostPort parse_host_port(std::string_view text) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    throw std::invalid_argument(
        fmt::format("'{}' is not HOST:PORT (for example 127.0.0.1:8125)", text));
  }
  std::string_view host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  const std::string_view port_text = text.substr(colon + 1);
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port == 0 ||
      port > 65535) {
    throw std::invalid_argument(
        fmt::format("'{}': port '{}' is not a number in 1..65535", text, port_text));
  }
  return HostPort{std::string(host), static_cast<std::uint16_t>(port)};
}

}  // namespace sightline::daemon
