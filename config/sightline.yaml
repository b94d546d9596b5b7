# Sightline configuration. Every key is optional: a missing key takes the default shown here.
# Unknown keys and out-of-range values are errors that name the key and the line.

sensor:
  model: vlp16              # vlp16 | puck-hires | hdl32e; the product byte is checked against it
  min_range_m: 0.4          # returns nearer than this are the robot itself [m]
  max_range_m: 100.0        # VLP-16 rated range [m]
  cut_azimuth_deg: 0.0      # a revolution starts at the first firing past this azimuth [deg]
  max_points_per_scan: 120000   # preallocated; 300 RPM dual return needs about 116k
  max_firings_per_scan: 8000    # preallocated; 300 RPM dual return has 3600
  data_port: 2368           # UDP port of data packets
  position_port: 8308       # UDP port of position (GPS/PPS) packets
  bind_address: 0.0.0.0     # live input: local address to listen on
  allowed_source: ""        # live input: only accept packets from this address ("" = any)
  receive_buffer_bytes: 4194304   # SO_RCVBUF request; raise net.core.rmem_max to match
  # calibration:            # override the manual's table (one value per laser id)
  #   elevation_deg: [-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15]
  #   vertical_offset_mm: [11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2]

# --- sightlined: threads, outputs, metrics, live odometry (docs/daemon.md) ---
threads:
  # Per thread: SCHED_FIFO priority 1..99 (0 = normal scheduler) and the CPUs to pin it to
  # ([] = any). Without CAP_SYS_NICE / LimitRTPRIO the daemon warns and runs at normal priority.
  # Keep RT priorities below 50: PREEMPT_RT runs NIC interrupt threads at 50.
  receiver: {priority: 40, cpus: []}   # packet receiver (live UDP or paced replay)
  odometry: {priority: 30, cpus: []}   # odometry receiver (UDP TUM lines or --odom file)
  realtime: {priority: 45, cpus: []}   # decode, assemble, accumulate, perception frames
  ptz: {priority: 20, cpus: []}        # waypoint planner and head driver
  output: {priority: 0, cpus: []}      # proposal/cluster files and base-station datagrams
  metrics: {priority: 0, cpus: []}     # StatsD sender
  lock_memory: true         # mlockall(MCL_CURRENT|MCL_FUTURE) at start-up (needs CAP_IPC_LOCK)
  prefault_stack_kib: 512   # stack each RT thread touches before its loop [KiB]
  cycle_us: 5000            # real-time loop period; work longer than this is an overrun [us]
  packet_queue: 4096        # receiver -> loop slots (about 5 s of VLP-16 packets); oldest dropped
  pose_queue: 1024          # odometry -> loop slots; oldest dropped
  output_queue: 1024        # loop -> output thread records; oldest dropped
  ready_timeout_s: 5.0      # READY=1 to systemd after the first packet, or after this long [s]

outputs:
  folder: /var/lib/sightline   # proposals.jsonl, clusters.jsonl, scans.jsonl (--out overrides)
  max_file_bytes: 16777216     # rotate a file when it would grow past this [bytes]
  keep_files: 5                # rotated files kept per output (name.1 .. name.N)
  udp_target: ""               # HOST:PORT of the base station for proposal datagrams ("" = off)

metrics:
  enabled: true                # StatsD health metrics (--metrics HOST:PORT overrides target)
  target: 127.0.0.1:8125       # HOST:PORT of the StatsD / DogStatsD / Telegraf listener
  interval_s: 1.0              # send period [s]
  prefix: sightline            # prepended to every metric name
  tags: ""                     # DogStatsD tags on every line, e.g. "robot:spot1,site:mine3"
  datagram_limit_bytes: 1432   # datagrams stay strictly below this (Fast Ethernet path MTU)

odometry_udp:
  enabled: true                # live mode: receive poses as TUM lines, one or more per datagram
  bind_address: 0.0.0.0        # local address to listen on
  port: 9870                   # UDP port
  allowed_source: ""           # only accept poses from this address ("" = any)
  replay_lookahead_s: 1.0      # replay: poses are released this far ahead of the packet clock [s]
