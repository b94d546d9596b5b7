// `sightline decode --pcap FILE --out points.csv|points.ply`: the points of a capture's scans.
#include <fmt/core.h>

#include <optional>

#include "commands.hpp"
#include "point_writer.hpp"
#include "sensor_options.hpp"
#include "sightline/drivers/pcap_reader.hpp"

namespace sightline::tools {
namespace {

struct DecodeArgs {
  std::string pcap;
  std::string out;
  SensorSelection sensor;
  bool all = false;
  std::optional<std::uint64_t> scan;
};

void run_decode(const DecodeArgs& args) {
  const config::SensorConfig sensor = resolve_sensor(args.sensor);
  drivers::PcapReader reader(args.pcap);
  SensorStream stream(sensor.stream);
  PointWriter writer(args.out);
  std::uint64_t written_scans = 0;
  const auto on_scan = [&](const Scan& scan) {
    if (args.scan) {
      if (scan.index != *args.scan) return;
    } else if (scan.partial && !args.all) {
      return;
    }
    writer.write(scan);
    ++written_scans;
  };
  drivers::UdpDatagram d;
  std::uint32_t data_index = 0;
  while (reader.next(d)) {
    if (d.dst_port == sensor.data_port) stream.push(d.payload, d.time_s, data_index++, on_scan);
  }
  stream.finish(on_scan);
  writer.close();

  const StreamWarnings& w = stream.warnings();
  if (w.model_mismatch) {
    fmt::print(stderr,
               "sightline decode: warning: {} packets do not fit a {} by their timing and "
               "azimuth step{}; they were not decoded\n",
               stream.counters().model_mismatch_packets,
               model_name(sensor.stream.calibration.model),
               w.timing_suggests
                   ? fmt::format(" (they fit a {}: try --model {})", model_name(*w.timing_suggests),
                                 model_name(*w.timing_suggests))
                   : "");
  }
  if (stream.counters().malformed_packets > 0) {
    fmt::print(stderr, "sightline decode: {} malformed data packets skipped\n",
               stream.counters().malformed_packets);
  }
  fmt::print("{} points in {} scans written to {} ({} scans in the capture{})\n",
             writer.points_written(), written_scans, args.out, stream.counters().scans,
             args.all || args.scan ? "" : "; partial scans at either end need --all");
}

}  // namespace

void add_decode_command(CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  CLI::App* cmd = app.add_subcommand("decode", "Decode a capture's scans to CSV or PLY points");
  cmd->add_option("--pcap", args->pcap, "Capture file (pcap or pcapng)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output file: points.csv or points.ply")->required();
  add_sensor_options(*cmd, args->sensor);
  cmd->add_flag("--all", args->all, "Also write the partial scans at either end");
  cmd->add_option("--scan", args->scan, "Write only scan K (0-based, as in the scan column)");
  cmd->callback([args] { run_decode(*args); });
}

}  // namespace sightline::tools
