#include "sightline/daemon/daemon_app.hpp"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>

#include "sightline/daemon/config_reload.hpp"
#include "sightline/daemon/health_report.hpp"
#include "sightline/daemon/odometry_receiver.hpp"
#include "sightline/daemon/output_writer.hpp"
#include "sightline/daemon/packet_sources.hpp"
#include "sightline/daemon/perception_stage.hpp"
#include "sightline/daemon/ptz_stage.hpp"
#include "sightline/daemon/realtime_loop.hpp"
#include "sightline/daemon/replay_odometry.hpp"
#include "sightline/daemon/rt_setup.hpp"
#include "sightline/daemon/signal_waiter.hpp"
#include "sightline/daemon/statsd.hpp"
#include "sightline/daemon/systemd_notifier.hpp"
#include "sightline/drivers/udp_source.hpp"

namespace sightline::daemon {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

ThreadRtSettings rt_settings(const char* name, const config::ThreadConfig& c) {
  return ThreadRtSettings{name, c.fifo_priority, c.cpus};
}

// Applies a thread's RT settings on that thread; warnings are logged once, before its loop.
void enter_thread(const char* name, const config::ThreadConfig& c, std::uint32_t prefault_kib) {
  const RtOutcome outcome = apply_to_current_thread(rt_settings(name, c));
  for (const auto& w : outcome.warnings) spdlog::warn("{}", w);
  if (outcome.fifo_applied || outcome.affinity_applied) {
    spdlog::info("thread {}: SCHED_FIFO {} {}, CPUs [{}] {}", name, c.fifo_priority,
                 outcome.fifo_applied ? "applied" : "not applied", fmt::join(c.cpus, ","),
                 outcome.affinity_applied ? "applied" : "not applied");
  }
  if (c.fifo_priority > 0 && prefault_kib > 0) prefault_stack(prefault_kib * 1024ULL);
}

// Everything the threads share; lives on the main thread's stack for the whole run.
struct Runtime {
  explicit Runtime(const config::DaemonConfig& d)
      : packets(d.threads.packet_queue),
        poses(d.threads.pose_queue),
        outputs(d.threads.output_queue),
        proposals(d.threads.proposal_queue),
        settled(64) {}
  RunState run_state;
  DropOldestQueue<PacketSlot> packets;
  DropOldestQueue<PoseSample> poses;
  DropOldestQueue<OutputRecord> outputs;
  DropOldestQueue<ProposalRecord> proposals;  // loop -> PTZ thread
  DropOldestQueue<HeadSettledEvent> settled;  // PTZ -> detector thread (a later issue)
  PtzShared ptz;
  PerceptionTunables tunables;  // main thread (SIGHUP) -> real-time loop
  LatestPose latest_pose;
  LoopShared loop;
  ReceiverCounters receiver;
};

}  // namespace

int run_daemon(const DaemonOptions& options) {
  // Signals first: every thread created below inherits the blocked mask.
  SignalWaiter signals;
  config::SightlineConfig cfg = config::load_config(options.config_path);
  config::DaemonConfig& d = cfg.daemon;
  if (!options.out_dir.empty()) d.outputs.folder = options.out_dir;
  if (!options.metrics.empty()) {
    d.metrics.target = options.metrics;
    d.metrics.enabled = true;
  }
  const bool replay = !options.replay_pcap.empty();

  if (d.threads.lock_memory) {
    const std::string warning = lock_all_memory();
    if (warning.empty()) {
      spdlog::info("memory locked (mlockall)");
    } else {
      spdlog::warn("{}", warning);
    }
  }

  auto rt = std::make_unique<Runtime>(d);
  SystemdNotifier notifier;

  // Inputs. Opening the capture or binding the sockets fails here, before READY.
  std::unique_ptr<ReplayClock> clock;
  std::unique_ptr<PacketSource> source;
  std::unique_ptr<ReplayOdometry> replay_odometry;
  std::unique_ptr<OdometryUdpReceiver> odometry_udp;
  if (replay) {
    clock = std::make_unique<ReplayClock>(options.speed);
    source = make_replay_source(options.replay_pcap, cfg.sensor.data_port, *clock);
    if (!options.odom_tum.empty()) {
      replay_odometry =
          std::make_unique<ReplayOdometry>(options.odom_tum, d.odometry_udp.replay_lookahead_s);
      spdlog::info("odometry: {} poses from {}", replay_odometry->size(), options.odom_tum);
    } else {
      spdlog::warn("replay without --odom: scans are recorded but no pose reaches the loop");
    }
  } else {
    drivers::UdpSourceOptions u;
    u.bind_address = cfg.sensor.bind_address;
    u.data_port = cfg.sensor.data_port;
    u.position_port = cfg.sensor.position_port;
    u.allowed_source = cfg.sensor.allowed_source;
    u.receive_buffer_bytes = cfg.sensor.receive_buffer_bytes;
    source = make_live_source(u, cfg.sensor.data_port);
    if (d.odometry_udp.enabled) {
      odometry_udp = std::make_unique<OdometryUdpReceiver>(
          OdometryReceiverOptions{d.odometry_udp.bind_address, d.odometry_udp.port,
                                  d.odometry_udp.allowed_source},
          rt->latest_pose, &rt->poses);
    }
  }
  OutputWriter writer(OutputOptions{d.outputs.folder, d.outputs.max_file_bytes,
                                    d.outputs.keep_files, d.outputs.udp_target});
  std::unique_ptr<StatsdSender> statsd;
  if (d.metrics.enabled) {
    const HostPort hp = parse_host_port(d.metrics.target);
    statsd = std::make_unique<StatsdSender>(hp.host, hp.port);
  }

  // Perception runs inside the loop through the FrameStage seam; the tee copies each proposal
  // into the PTZ thread's queue (planner + head driver, ptz_stage.hpp).
  auto perception_stage = std::make_unique<PerceptionStage>(cfg.perception, &rt->tunables);
  ProposalTee proposal_tee(*perception_stage, rt->proposals);
  FrameStage* stage = &proposal_tee;
  std::unique_ptr<PtzStage> ptz;
  const bool head_profile_found =
      cfg.head.profile_given || std::filesystem::exists(cfg.head.profile);
  if (cfg.head.enabled && !head_profile_found) {
    spdlog::error("PTZ head: default profile {} not found; set head.profile (head unavailable)",
                  cfg.head.profile);
    rt->ptz.state.store(PtzState::kUnavailable);
  }
  if (cfg.head.enabled && head_profile_found) {
    PtzStageOptions po;
    po.head = config::load_head_config(cfg.head.profile);
    if (!cfg.head.device.empty()) po.head.link.device = cfg.head.device;
    if (cfg.head.baud != 0) po.head.link.baud = cfg.head.baud;
    po.planner = cfg.planner;
    po.out_folder = d.outputs.folder;
    po.max_file_bytes = d.outputs.max_file_bytes;
    po.keep_files = d.outputs.keep_files;
    po.udp_target = d.outputs.udp_target;
    ptz = std::make_unique<PtzStage>(po, rt->proposals, rt->settled, rt->latest_pose, rt->ptz);
  }
  spdlog::info("perception: {:.1f} MiB preallocated for the frame pipeline",
               static_cast<double>(perception_stage->memory_bytes()) / (1024.0 * 1024.0));
  LoopOptions loop_options;
  loop_options.stream = cfg.sensor.stream;
  loop_options.data_port = cfg.sensor.data_port;
  loop_options.position_port = cfg.sensor.position_port;
  loop_options.cycle_us = d.threads.cycle_us;
  RealTimeLoop loop(loop_options, LoopQueues{rt->packets, rt->poses, rt->outputs}, stage, rt->loop);
  HealthReport health(
      HealthSources{rt->loop, rt->receiver, rt->packets, rt->poses, rt->outputs, rt->latest_pose,
                    odometry_udp ? &odometry_udp->counters() : nullptr, &writer.counters(),
                    stage != nullptr, &rt->ptz, &rt->proposals, &rt->tunables});
  spdlog::info("sightlined: {} input{}, outputs in {}, metrics {}", source->kind(),
               replay ? " " + options.replay_pcap : "", d.outputs.folder,
               statsd ? d.metrics.target : "off");
  if (!ptz) spdlog::warn("PTZ head: disabled in the configuration (head.enabled: false)");

  const std::uint32_t prefault_kib = d.threads.prefault_stack_kib;
  RunState& run_state = rt->run_state;
  std::atomic<double> metrics_interval_s{d.metrics.interval_s};

  std::thread loop_thread([&] {
    enter_thread("sl-realtime", d.threads.realtime, prefault_kib);
    loop.run(run_state);
  });
  std::thread receiver_thread([&] {
    enter_thread("sl-receiver", d.threads.receiver, prefault_kib);
    try {
      source->run(rt->packets, rt->receiver, run_state);
    } catch (const std::exception& e) {
      spdlog::error("receiver: {}", e.what());
      rt->receiver.source_done.store(true);
    }
  });
  std::thread odometry_thread([&] {
    enter_thread("sl-odometry", d.threads.odometry, prefault_kib);
    if (replay_odometry) {
      replay_odometry->run(*clock, rt->latest_pose, rt->poses, run_state);
    } else if (odometry_udp) {
      odometry_udp->run(run_state);
    }
  });
  std::thread output_thread([&] {
    enter_thread("sl-output", d.threads.output, 0);
    writer.run(rt->outputs, rt->loop.finished);
  });
  std::thread ptz_thread([&] {
    enter_thread("sl-ptz", d.threads.ptz, prefault_kib);
    if (ptz) ptz->run(run_state);
  });
  std::atomic<bool> outputs_done{false};
  std::thread metrics_thread([&] {
    enter_thread("sl-metrics", d.threads.metrics, 0);
    if (!statsd) return;
    StatsdBatcher batch(d.metrics.prefix, d.metrics.tags, d.metrics.datagram_limit_bytes);
    auto next = Clock::now();
    for (;;) {
      const bool last = outputs_done.load(std::memory_order_acquire);
      health.add_metrics(batch);
      statsd->send(batch.take_datagrams());
      if (last) break;
      next += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(metrics_interval_s.load()));
      while (Clock::now() < next && !outputs_done.load(std::memory_order_acquire)) {
        std::this_thread::sleep_for(milliseconds(20));
      }
    }
  });

  // Main thread: readiness, status, watchdog, signals.
  const auto started = Clock::now();
  bool ready = false;
  WatchdogGate gate;
  const auto watchdog = notifier.watchdog_interval();
  const milliseconds tick =
      watchdog ? std::max(milliseconds(10), std::chrono::duration_cast<milliseconds>(*watchdog) / 4)
               : milliseconds(100);
  auto next_status = Clock::now();
  std::optional<Clock::time_point> done_since;
  int exit_code = 0;
  perception::PerceptionOptions running_perception = cfg.perception;
  std::uint32_t tunables_logged = 0;
  while (true) {
    const SignalEvent ev = signals.wait_for(tick);
    if (ev == SignalEvent::kShutdown) {
      spdlog::info("signal {}: shutting down", signals.last_signal());
      break;
    }
    if (ev == SignalEvent::kReload) {
      run_state.request_reload();
      reload_config(options.config_path,
                    ReloadTargets{running_perception, rt->tunables, metrics_interval_s});
    }
    const std::uint32_t tunables_now = rt->tunables.applied_version.load(std::memory_order_acquire);
    if (tunables_now != tunables_logged) {
      tunables_logged = tunables_now;
      spdlog::info("perception: reloaded tunables (version {}) in effect from frame {}",
                   tunables_now, rt->tunables.applied_at_frame.load(std::memory_order_relaxed));
    }
    const auto now = Clock::now();
    if (!ready && (rt->loop.first_packet.load() ||
                   now - started > std::chrono::duration<double>(d.threads.ready_timeout_s))) {
      ready = true;
      notifier.ready(health.status_line());
      spdlog::info("ready: {}", health.status_line());
    }
    if (watchdog && gate.should_pet(rt->loop.heartbeat.load(std::memory_order_acquire))) {
      notifier.watchdog();
    }
    if (now >= next_status) {
      notifier.status(health.status_line());
      next_status = now + std::chrono::seconds(2);
    }
    if (options.exit_when_done && rt->receiver.source_done.load() &&
        rt->packets.counters().depth == 0) {
      if (!done_since) done_since = now;
      if (now - *done_since > milliseconds(300)) {
        spdlog::info("replay finished");
        break;
      }
    }
  }

  // Graceful stop: the receiver and odometry return, the loop drains its queue, finishes the
  // scan in progress and a due frame, then the writer flushes everything and metrics send once
  // more.
  notifier.stopping("stopping: flushing outputs");
  run_state.request_stop();
  receiver_thread.join();
  odometry_thread.join();
  loop_thread.join();
  ptz_thread.join();
  output_thread.join();
  outputs_done.store(true, std::memory_order_release);
  metrics_thread.join();
  spdlog::info("stopped: {}; wrote {} scans, {} frames, {} proposals to {}", health.status_line(),
               writer.counters().scans.load(), writer.counters().frames.load(),
               writer.counters().proposals.load(), d.outputs.folder);
  if (writer.counters().write_errors.load() > 0) exit_code = 1;
  return exit_code;
}

}  // namespace sightline::daemon
