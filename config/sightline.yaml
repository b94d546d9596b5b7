# Sightline configuration. Every key is optional: a missing key takes the value shown here, which
# is the built-in default (a test holds the two together). docs/configuration.md lists every key
# with its type, allowed values, unit and whether a SIGHUP applies it live; `sightlined
# --check-config FILE` prints a file's effective values and the memory they preallocate.
# Unknown keys, keys given twice and out-of-range values are errors that name the key and the line.

sensor:
  model: vlp16              # vlp16 | puck-hires | hdl32e; the product byte is checked against it
  min_range_m: 0.4          # returns nearer than this are the robot itself [m]
  max_range_m: 100.0        # farther returns are dropped: the VLP-16's rated range [m]
  cut_azimuth_deg: 0.0      # a revolution starts at the first firing past this azimuth [deg]
  max_points_per_scan: 120000   # preallocated; 300 RPM dual return needs about 116k
  max_firings_per_scan: 8000    # preallocated; 300 RPM dual return has 3600
  data_port: 2368           # UDP port of data packets
  position_port: 8308       # UDP port of position (GPS/PPS) packets
  bind_address: 0.0.0.0     # live input: local address to listen on
  allowed_source: ""        # live input: only accept packets from this address, and from this
                            # source port if given, e.g. 192.168.1.201:2368 ("" = any)
  receive_buffer_bytes: 4194304   # SO_RCVBUF request; raise net.core.rmem_max to match
  # calibration:            # override the model's table from its manual (one value per laser id;
  #                         # default: the table of sensor.model, here the VLP-16's)
  #   elevation_deg: [-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15]
  #   vertical_offset_mm: [11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2]

# --- sightlined: threads, outputs, metrics, live odometry (docs/daemon.md) ---
threads:
  # Per thread: SCHED_FIFO priority 1..99 (0 = normal scheduler) and the CPUs to pin it to
  # ([] = any). Without CAP_SYS_NICE / LimitRTPRIO the daemon warns and runs at normal priority.
  # Keep RT priorities below 50: PREEMPT_RT runs NIC interrupt threads at 50.
  receiver: {priority: 40, cpus: []}   # packet receiver (live UDP or paced replay)
  odometry: {priority: 30, cpus: []}   # odometry receiver (UDP TUM lines or --odom file)
  realtime: {priority: 45, cpus: []}   # decode and assemble scans
  perception: {priority: 35, cpus: []} # accumulation and perception frames
  ptz: {priority: 20, cpus: []}        # waypoint planner and head driver
  detector: {priority: 0, cpus: []}    # the detector on the PTZ camera's frames
  output: {priority: 0, cpus: []}      # proposal/cluster files and base-station datagrams
  metrics: {priority: 0, cpus: []}     # StatsD sender
  lock_memory: true         # mlockall(MCL_CURRENT|MCL_FUTURE) at start-up (needs CAP_IPC_LOCK)
  prefault_stack_kib: 512   # stack each RT thread touches before its loop [KiB]
  cycle_us: 25000           # real-time loop period; a cycle longer than this is an overrun [us]
  packet_queue: 4096        # receiver -> loop slots (about 5 s of VLP-16 packets); oldest dropped
  pose_queue: 1024          # odometry -> perception and -> PTZ thread slots (each); oldest dropped
  output_queue: 4096        # each stage -> output thread record slots; oldest dropped
  proposal_queue: 1024      # perception -> PTZ thread (planner) proposals; oldest dropped
  scan_buffers: 8           # loop -> perception scans waiting for their poses; none free: dropped
  view_frames: 4            # PTZ -> detector camera frames in flight
  detector_backlog: 2       # views waiting behind the detector before the oldest is dropped
  ready_timeout_s: 5.0      # READY=1 to systemd after the first packet, or after this long [s]

outputs:
  folder: /var/lib/sightline   # proposals.jsonl, clusters.jsonl, scans.jsonl (--out overrides)
  max_file_bytes: 16777216     # rotate a file when it would grow past this [bytes]
  keep_files: 5                # rotated files kept per output (name.1 .. name.N)
  clusters: true               # write clusters.jsonl (every frame's clusters)
  udp_target: ""               # HOST:PORT of the base station for proposal, head-move and
                               # detection datagrams ("" = off)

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
  allowed_source: ""           # only accept poses from this address, and from this source port
                               # if given, e.g. 10.0.0.5:9870 ("" = any)
  replay_lookahead_s: 1.0      # replay: poses are released this far ahead of the packet clock [s]

odometry:                      # which poses are believable (live and replayed odometry)
  max_speed_m_s: 10.0          # a pose farther from the last accepted one is a jump, not used
                               # (0 = off) [m/s]
  max_rotation_deg_s: 360.0    # ... or turned faster than this (0 = off) [deg/s]
  relocalisation_poses: 5      # jumped poses in a row that agree with each other become the new
                               # track (window and proposal memory restart)

faults:
  sensor_silence_s: 1.0        # no data packet this long after the first: STATUS degraded [s]
  odometry_stale_s: 1.0        # the newest pose this old (after the first): odometry stale [s]
  quiet_s: 5.0                 # a counted fault (refused datagrams, jumps, ...) is over after
                               # this long without a new one [s]

head:
  enabled: true                # drive the PTZ head (false: no PTZ thread, head reported disabled)
  profile: heads/sony_evi_d70.yaml   # head profile (config/heads/*.yaml), relative to this file
  device: /dev/ttyPTZ          # serial device or udev symlink ("" = the profile's link.device);
                               # absent at start-up: the daemon runs on and reconnects with backoff
  baud: 0                      # 0 = the profile's link.baud; else 1200..115200

# --- cameras (docs/cameras.md): where sightlined takes the PTZ camera's frames from, and the
# robot's static cameras that `sightline replay --camera-sim` renders for comparison ---
camera:
  kind: none                   # none | v4l2 | stream | gstreamer | video_file | image_folder
  device: /dev/video0          # v4l2: the device node or its udev symlink
  url: ""                      # stream: rtsp://... or http://HOST:PORT/stream.mjpg
  pipeline: ""                 # gstreamer: a pipeline ending in appsink
  path: ""                     # video_file / image_folder: relative to this file
  width: 0                     # v4l2: size to ask for (0 = the device's own) [px]
  height: 0                    # [px]
  fps: 0.0                     # v4l2: rate to ask for; replays: playback rate (0 = own) [Hz]
  fourcc: ""                   # v4l2: pixel format, e.g. MJPG ("" = the device's)
  loop: false                  # replays: start again at the end
  open_timeout_ms: 5000        # opening a stream gives up after this long [ms]
  stall_timeout_ms: 2000       # no frame for this long: lost, reopened with backoff [ms]
  reconnect_initial_ms: 200    # reopening waits this long after a failure ... [ms]
  reconnect_max_ms: 5000       # ... doubling up to this [ms]
  latency_ms: 0                # subtracted from each frame's arrival time [ms]
  capture_timeout_s: 0.5       # after the head settles, wait this long for a frame [s]

static_cameras:                # the paper's robot: four cameras across the forward hemisphere
  enabled: true                # replay --camera-sim renders them and runs the detector on them
  rate_hz: 2.0                 # each camera's frames per second of mission time [Hz]
  front_left_outer: {mount_xyz_m: [0.25, 0, -0.3], mount_rpy_deg: [0, 0, 67.5], width: 640, height: 480,
                     hfov_deg: 50, led_intensity_cd: 250, led_half_power_deg: 35}
  front_left: {mount_xyz_m: [0.25, 0, -0.3], mount_rpy_deg: [0, 0, 22.5], width: 640, height: 480,
               hfov_deg: 50, led_intensity_cd: 250, led_half_power_deg: 35}
  front_right: {mount_xyz_m: [0.25, 0, -0.3], mount_rpy_deg: [0, 0, -22.5], width: 640, height: 480,
                hfov_deg: 50, led_intensity_cd: 250, led_half_power_deg: 35}
  front_right_outer: {mount_xyz_m: [0.25, 0, -0.3], mount_rpy_deg: [0, 0, -67.5], width: 640,
                      height: 480, hfov_deg: 50, led_intensity_cd: 250, led_half_power_deg: 35}

# --- waypoint planner: what the PTZ camera looks at next (sightlined's PTZ thread and
# `sightline replay`; include/sightline/planner/waypoint_planner.hpp) ---
planner:
  image_fraction: 0.25         # share of the image width an object should span (sets the zoom;
                               # a quarter keeps the object in view while the robot moves)
  min_unobserved_voxels: 4     # fewer unseen voxels in the object's box: already observed, skip
  max_range_m: 60.0            # farther proposals are not worth a look [m]
  frustum_rays_h: 64           # rays cast across the camera view when marking it observed
  frustum_rays_v: 36           # ... and down it
  frustum_max_range_m: 40.0    # marking stops here even if the LiDAR saw farther [m]
  observed_fov_fraction: 0.5   # share of the view's width and height, about its centre, that a
                               # capture marks observed: objects near the edge of a view aimed at
                               # another get their own look (1 = the whole frame)
  mark_band_m: 1.0             # depth band in front of the seen surface that is marked too [m]
  resolved_range_wide_m: 3.5   # a capture observes surfaces up to this range at the widest zoom,
                               # farther in proportion to the magnification [m]
  resolved_object_size_m: 0.5  # ... for an object this large; a smaller proposal's voxels count as
                               # seen only from proportionally nearer (same pixels on target) [m]
  map:
    voxel_size_m: 0.2          # observed-voxel map resolution [m]
    capacity: 262144           # voxels held (preallocated); the oldest are evicted beyond
    evict_fraction: 0.125      # share of the oldest voxels dropped per eviction pass
  queue:
    capacity: 64               # pending waypoints (preallocated)
    stale_after_s: 10.0        # a waypoint older than this is dropped, not visited [s]
    order: nearest_first       # nearest_first | oldest_first
    merge_margin_deg: 1.0      # a proposal merges into a queued view only this far inside its edge [deg]

# --- detector: confirms artifacts in the PTZ camera's image (docs/detector.md; the daemon builds
# it at start-up and refuses a missing or unloadable model) ---
detector:
  kind: onnx                   # onnx | hog | none
  model_path: detector/sightline_artifacts.onnx  # relative to this file; trained on simulated
                               # missions (its held-out report: detector/*.report.json)
  input_width: 256             # the network input the image is letterboxed to (the model's) [px]
  input_height: 192            # ... and its height (4:3 frames fill it) [px]
  class_names: [backpack, survivor, drill, fire_extinguisher, helmet, rope, vent]  # model order
  confidence_threshold: 0.35   # tuned for the shipped model: detections below are dropped
  nms_iou: 0.45                # a box overlapping a kept one of its class by more is suppressed
  layout: auto                 # auto | yolov5 | yolov8 (auto: from the output's shape)
  max_detections: 100          # detections kept per image, highest confidence first
  threads: 1                   # OpenCV worker threads (process-wide)
  hog:                         # kind hog: OpenCV's people detector
    class_name: survivor       # the one class it reports
    hit_threshold: 0.0         # SVM margin a window needs
    scale: 1.05                # pyramid step, above 1
    win_stride: 8              # window step, a multiple of 8 [px]
    group_threshold: 2         # overlapping windows a detection needs

# --- perception: accumulation to object proposals (docs/perception.md); the paper's Table 1 but
# for the tuned range-image size, ground bend and cluster filters (config/table1.yaml states the
# paper's values) ---
perception:
  accumulation:
    window_scans: 10          # N_c: scans in the sliding window
    max_points_per_scan: 60000   # preallocated per window slot; more points are dropped (counted)
    min_translation_m: 0.15   # d_min: a scan enters after the robot moved this far [m] ...
    min_rotation_deg: 30.0    # theta_min: ... or turned this much since the last admitted [deg]
    frame_rate_hz: 2.0        # f: the window becomes a frame (images, clusters) this often [Hz]
    deskew: true              # move each point by the pose at its own firing time
    pose_capacity: 4096       # odometry poses kept (live); replay holds the whole file
    max_pose_gap_s: 0.25      # interpolating across a longer odometry gap is an error [s]
    max_pose_latency_s: 0.5   # a scan waits this long (sensor time) for its pose, then is dropped [s]
  projection:
    # Tuned on the simulated missions: 0.22 x 0.2 deg pixels keep more of the window's
    # distinct returns on a far, small object than the paper's 180 x 1200 (0.33 x 0.3 deg);
    # 0.2 deg is the VLP-16's firing step at 600 RPM. The frame costs about 2.3x as much.
    rows: 270                 # tuned (paper: 180): range image rows (row 0 = lowest elevation)
    cols: 1800                # tuned (paper: 1200): columns over 360 deg (column 0 = azimuth 0)
    elevation_min_deg: -30.0  # bottom edge of the image [deg]
    elevation_max_deg: 30.0   # top edge of the image [deg]
    min_range_m: 0.3          # nearer returns (the robot) are not projected [m]
    max_range_m: 100.0        # farther returns are not projected [m]
  images:
    fill: true                # fill empty rows by interpolating the rows above and below
    fill_max_gap_rows: 9      # tuned with rows (paper image: 6): never across more empty rows
    fill_max_range_jump: 0.1  # nor across a relative range jump above this (a discontinuity)
    smooth: true              # masked Gaussian smoothing of range and intensity
    smooth_kernel_size: 5     # odd kernel width [pixels]
    smooth_sigma_px: 1.0      # Gaussian sigma [pixels]
    normal_max_range_jump: 0.1   # neighbours beyond this relative range jump give no normal
  ground:
    enabled: true             # Bogoslavskyi-Stachniss ground removal, gravity-aligned
    min_baseline_m: 0.15      # row inclination over at least this distance (noise robustness) [m]
    max_baseline_rows: 18     # tuned with rows (paper image: 12): ... at most this many rows down
    savitzky_golay_window: 5  # 5, 7 or 9: quadratic smoothing of inclination along a column
    start_angle_deg: 20.0     # seeds in the lowest rows are flatter than this [deg]
    max_angle_deg: 25.0       # no ground steeper than this [deg]
    max_angle_step_deg: 5.0   # inclination change between neighbouring ground pixels [deg]
    max_bend_deg: 4.0         # tuned (before: 8): inclination change against the baseline
                              # partner [deg]; an object's foot bends faster than a floor
                              # undulates (docs/simulation.md)
    max_height_step_m: 0.08   # height change between neighbours (plus slope x distance) [m]
    seed_rows: 12             # tuned with rows (paper image: 8): seeds are searched among this
                              # many lowest valid rows per column
  labeling:
    segmentation: full        # depth | depth+intensity | full (--segmentation overrides)
    beta_min_deg: 14.0        # beta_min: depth angle above which neighbours join [deg]
    intensity_min: 25.0       # I_min: darker pixels are background (intensity modes)
    intensity_jump: 60.0      # I_n: neighbours differing more in intensity do not join
    min_cluster_points: 10    # smaller components are speckle, never reported
    max_clusters: 2048        # preallocated clusters per frame; more are counted and dropped
  filters:                    # tuned on simulated missions (docs/simulation.md); the paper's
                              # Table 1 values: config/table1.yaml
    volume_box: oriented      # oriented (PCA box of the points) | axis_aligned (LiDAR frame)
    volume_min_m3: 0.001      # V_min [m^3] (Table 1: 0.01; a drill's visible part is 0.002-0.006)
    volume_max_m3: 0.8        # V_max [m^3]
    points_min: 50            # n_min: pixels of the cluster, up to points_full_range_m
    points_max: 5000          # n_max
    points_full_range_m: 3.0  # beyond this n_min falls as (this / range)^2 (0 = fixed n_min) [m]
    points_min_far: 10        # ... but never below this many pixels
    volume_full_range_m: 5.0  # beyond this V_min falls as (this / range)^2 (0 = fixed V_min) [m]
    volume_min_far_m3: 0.0005 # ... but never below this [m^3]; a far rope coil shows 0.0001-0.0009
    normal_std_min: 0.2       # sigma: flat walls have less spread of their unit normals (Table 1:
                              # 0.01, which every wall patch exceeds at 8 mm range noise)
    normal_std_max: 0.999     # more spread means no normals at all: a sliver (1 = off)
    intensity_mean_min: 30.0  # cluster mean intensity; dim wall patches pass I_min pixel by pixel
    height_max_m: 1.3         # world z extent; door frames, wall edges are taller (0 = off) [m]
    thickness_ratio_min: 0.06 # sqrt(smallest / middle PCA eigenvalue); door leaves and wall
                              # patches are planes (0.03-0.05), artifacts solid (0 = off)
    tall_height_m: 0.8        # a cluster taller than this [m] (0 = off) ...
    tall_normal_std_min: 0.45 # ... needs this normal spread: door leaves are tall and smooth
  proposals:
    enabled: true             # merge clusters one camera view covers
    fov_wide_deg: 60.0        # PTZ horizontal field of view, widest zoom [deg]
    fov_tele_deg: 2.5         # ... longest zoom [deg]
    aspect: 1.7778            # horizontal / vertical field of view
    fill_fraction: 0.5        # the view frames the nearer cluster to fill this share
    max_distance_m: 0.6       # only fragments this close (centre to centre) merge [m]
    unique_radius_m: 0.5      # a proposal within this of an earlier one is not new [m]
    max_remembered: 8192      # earlier proposal centres kept for the uniqueness test

# --- limits: what a load refuses (docs/configuration.md, "Memory budget") ---
limits:
  memory_budget_mib: 1024      # refuse a configuration that preallocates more than this [MiB];
                               # this file's takes about 95 (sightlined --check-config prints it)
