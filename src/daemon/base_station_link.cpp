#include "sightline/daemon/base_station_link.hpp"

#include <fmt/format.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <stdexcept>

#include "sightline/daemon/statsd.hpp"

namespace sightline::daemon {

namespace asio = boost::asio;

struct BaseStationLink::Impl {
  asio::io_context io;
  asio::ip::udp::socket socket{io};
  asio::ip::udp::endpoint destination;
};

BaseStationLink::BaseStationLink(const std::string& host_port) : impl_(std::make_unique<Impl>()) {
  const HostPort hp = parse_host_port(host_port);
  boost::system::error_code ec;
  asio::ip::udp::resolver resolver(impl_->io);
  auto results = resolver.resolve(hp.host, std::to_string(hp.port), ec);
  if (ec || results.empty()) {
    throw std::runtime_error(fmt::format("outputs.udp_target '{}' does not resolve: {}", host_port,
                                         ec ? ec.message() : "no address"));
  }
  impl_->destination = *results.begin();
  impl_->socket.open(impl_->destination.protocol(), ec);
  if (ec) throw std::runtime_error("cannot open the base-station UDP socket: " + ec.message());
}

BaseStationLink::~BaseStationLink() = default;

bool BaseStationLink::send(std::string_view line) {
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(line.data(), line.size()), impl_->destination, 0, ec);
  (ec ? errors_ : sent_).fetch_add(1, std::memory_order_relaxed);
  return !ec;
}

}  // namespace sightline::daemon
