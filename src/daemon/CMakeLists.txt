# sightlined: the long-running service. The runtime pieces (queues, metrics, systemd, RT set-up,
# signals, outputs, odometry over UDP) form a library so tests can exercise each one alone.
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(Threads REQUIRED)

sightline_library(sightline_daemon_runtime
  SOURCES
    statsd.cpp
    systemd_notifier.cpp
    rt_setup.cpp
    signal_waiter.cpp
    cycle_stats.cpp
    rotating_file.cpp
    tum_line.cpp
    odometry_receiver.cpp
  PUBLIC_DEPS Boost::headers fmt::fmt Threads::Threads
  PRIVATE_DEPS PkgConfig::LIBSYSTEMD)
