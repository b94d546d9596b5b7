#!/usr/bin/env python3
"""Load benchmark and soak of a live sightlined on loopback (./run load, ./run soak).

Both start sightlined live on a config copy with free loopback ports and feed it with
`sightline play` (a simulated mission looped, its odometry as UDP datagrams). Standard library
only: the figures come from /proc, sightline play's summary, sightlined's StatsD datagrams and
its final "stopped:" log line.

  load: one fresh daemon per rate; sent, received, dropped (packet queue), lost, kernel drops
        (the drops column of /proc/net/udp for the data socket, before and after) and the
        daemon's CPU (utime + stime of /proc/PID/stat over the run).
  soak: one daemon fed for the whole run; VmRSS, open descriptors and threads sampled every
        interval into soak.csv, then a verdict: flat or growing.
"""

import argparse
import csv
import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

RSS_GROWTH_LIMIT_KIB = 4 * 1024  # "flat": RSS within 4 MiB of the first sample


def free_udp_ports(n):
    """n distinct free UDP ports on 127.0.0.1 (held open together so they differ)."""
    socks = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


class StatsdListener:
    """Sums sightlined's StatsD counters (name:value|c) and keeps the last gauge values."""

    def __init__(self, port):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", port))
        self.sock.settimeout(0.2)
        self.counters, self.gauges = {}, {}
        self.lock = threading.Lock()
        self.stopping = False
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while not self.stopping:
            try:
                data = self.sock.recv(65536).decode("utf-8", "replace")
            except socket.timeout:
                continue
            with self.lock:
                for line in data.splitlines():
                    self._take(line)

    def _take(self, line):
        m = re.match(r"([^:]+):([-0-9.eE+]+)\|(c|g|ms)(?:\|#(.*))?$", line)
        if not m:
            return
        name = m.group(1) + ("#" + m.group(4) if m.group(4) else "")
        value = float(m.group(2))
        if m.group(3) == "c":
            self.counters[name] = self.counters.get(name, 0.0) + value
        else:
            self.gauges[name] = value

    def counter(self, name):
        with self.lock:
            return int(sum(v for k, v in self.counters.items() if k.split("#")[0].endswith(name)))

    def close(self):
        self.stopping = True
        self.thread.join()
        self.sock.close()


def write_config(root, out, ports, lock_memory):
    """The shipped config with loopback ports, no RT privileges needed and no head device."""
    text = (root / "config" / "sightline.yaml").read_text()
    subs = [
        (r"(?m)^(  data_port:) \d+", rf"\1 {ports['data']}"),
        (r"(?m)^(  position_port:) \d+", rf"\1 {ports['position']}"),
        (r"(?m)^(  bind_address:) \S+", r"\1 127.0.0.1"),
        (r'(?m)^(  allowed_source:) ""', r'\1 "127.0.0.1"'),
        (r"(?m)^(  port:) 9870", rf"\1 {ports['odometry']}"),
        (r"(?m)^(  target:) 127\.0\.0\.1:\d+", rf"\1 127.0.0.1:{ports['metrics']}"),
        (r"priority: \d+", "priority: 0"),
        (r"(?m)^(  lock_memory:) true", r"\1 " + ("true" if lock_memory else "false")),
        (r"(?m)^(  profile:) heads/", rf"\1 {root}/config/heads/"),
        (r"(?m)^(  model_path:) detector/", rf"\1 {root}/config/detector/"),
    ]
    for pattern, repl in subs:
        text, n = re.subn(pattern, repl, text)
        if n == 0:
            sys.exit(f"load_soak: config/sightline.yaml has no line matching {pattern}")
    # The odometry block's enabled flag is the first "enabled:" after "odometry_udp:".
    text = re.sub(r"(odometry_udp:\n  enabled:) \w+", r"\1 true", text)
    # No PTZ device on this machine: the head thread would only retry the missing port.
    text = re.sub(r"(\nhead:\n  enabled:) \w+", r"\1 false", text)
    path = out / "sightline.yaml"
    path.write_text(text)
    return path


def udp_drops(port):
    """The drops column of /proc/net/udp for the socket bound to 127.0.0.1:port."""
    want = f"0100007F:{port:04X}"
    with open("/proc/net/udp") as f:
        for line in f.readlines()[1:]:
            fields = line.split()
            if fields[1] == want:
                return int(fields[-1])
    return None


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        # Fields after the parenthesised name; utime and stime are fields 14 and 15.
        rest = f.read().rsplit(")", 1)[1].split()
    return (int(rest[11]) + int(rest[12])) / os.sysconf("SC_CLK_TCK")


def status_field(pid, name):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(name + ":"):
                return int(line.split()[1])
    return 0


class Daemon:
    """sightlined live on the config copy; stops with SIGTERM and reads its final line."""

    def __init__(self, bin_dir, config, run_dir):
        run_dir.mkdir(parents=True, exist_ok=True)
        self.log_path = run_dir / "sightlined.log"
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            [str(bin_dir / "sightlined"), "--config", str(config), "--out", str(run_dir)],
            stdout=self.log, stderr=subprocess.STDOUT)
        self.pid = self.proc.pid

    def wait_started(self, data_port, timeout_s=30.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                sys.exit(f"load_soak: sightlined exited early; see {self.log_path}")
            if udp_drops(data_port) is not None and "sightlined:" in self.log_path.read_text():
                return
            time.sleep(0.1)
        sys.exit(f"load_soak: sightlined did not bind its data port; see {self.log_path}")

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()
        text = self.log_path.read_text()
        m = re.search(r"stopped: \w[^:]*: (\d+) pkts \((\d+) dropped, (\d+) malformed, (\d+) lost\), "
                      r"(\d+) scans, (\d+) frames", text)
        if not m:
            return {"exit": self.proc.returncode}
        keys = ["received", "dropped", "malformed", "lost", "scans", "frames"]
        result = {k: int(v) for k, v in zip(keys, m.groups())}
        result["exit"] = self.proc.returncode
        return result


def play_command(bin_dir, sim, ports, speed, extra):
    return [str(bin_dir / "sightline"), "play", "--pcap", str(sim / "scan.pcap"),
            "--odom", str(sim / "odom.tum"), "--host", "127.0.0.1",
            "--data-port", str(ports["data"]), "--position-port", str(ports["position"]),
            "--odom-port", str(ports["odometry"]), "--speed", str(speed), "--loop", "0"] + extra


def parse_play(text):
    m = re.search(r"sent: data (\d+) datagrams \((\d+) bytes\), position (\d+) \((\d+) bytes\), "
                  r"odometry (\d+)", text)
    rate = re.search(r"rate: ([0-9.]+) data packets/s over ([0-9.]+) s = ([0-9.]+)x", text)
    if not m or not rate:
        sys.exit(f"load_soak: unexpected sightline play output:\n{text}")
    return {"sent_data": int(m.group(1)), "sent_position": int(m.group(3)),
            "sent_odometry": int(m.group(5)), "play_rate_pps": float(rate.group(1)),
            "play_seconds": float(rate.group(2)), "achieved_x": float(rate.group(3))}


def setup(args, name):
    root, bin_dir = Path(args.root).resolve(), Path(args.bin).resolve()
    out = root / "out" / name
    out.mkdir(parents=True, exist_ok=True)
    sim = out / "sim"
    if not (sim / "scan.pcap").exists() or not (sim / "odom.tum").exists():
        subprocess.run([str(bin_dir / "sightline"), "simulate", "--scene", "mine", "--seed", "1",
                        "--duration", str(args.mission_s), "--out", str(sim)], check=True,
                       stdout=subprocess.DEVNULL)
    return root, bin_dir, out, sim


def start_daemon(root, bin_dir, out, run_name, lock_memory=False):
    names = ["data", "position", "odometry", "metrics"]
    ports = dict(zip(names, free_udp_ports(len(names))))
    config = write_config(root, out, ports, lock_memory)
    statsd = StatsdListener(ports["metrics"])
    daemon = Daemon(bin_dir, config, out / run_name)
    daemon.wait_started(ports["data"])
    return ports, statsd, daemon


def run_load(args):
    root, bin_dir, out, sim = setup(args, "load")
    rows = []
    for speed in args.rates:
        ports, statsd, daemon = start_daemon(root, bin_dir, out, f"run-{speed:g}x")
        drops0, cpu0, t0 = udp_drops(ports["data"]), cpu_seconds(daemon.pid), time.monotonic()
        play = subprocess.run(play_command(bin_dir, sim, ports, speed,
                                           ["--duration", str(args.duration_s)]),
                              capture_output=True, text=True, check=True)
        time.sleep(1.0)  # the daemon drains its socket and queue
        drops1, cpu1, t1 = udp_drops(ports["data"]), cpu_seconds(daemon.pid), time.monotonic()
        time.sleep(args.metrics_wait_s)  # one more metrics datagram covers the drained tail
        final = daemon.stop()
        statsd.close()
        row = {"speed": speed, **parse_play(play.stdout), **final,
               "kernel_drops": (drops1 or 0) - (drops0 or 0),
               "cpu_s": round(cpu1 - cpu0, 2), "wall_s": round(t1 - t0, 2),
               "odometry_poses": statsd.counter("odometry.poses"),
               "scans_no_pose": statsd.counter("scans.no_pose")}
        row["cpu_percent"] = round(100.0 * row["cpu_s"] / row["wall_s"], 1)
        rows.append(row)
        print(f"  {speed:g}x: {json.dumps(row)}", flush=True)
    (out / "load.json").write_text(json.dumps(rows, indent=2) + "\n")
    print_load_table(rows, args.duration_s)


def print_load_table(rows, duration_s):
    print(f"\nload: {duration_s:g} s per rate, live UDP on loopback "
          f"({os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f})")
    print("| rate | achieved | sent (data+pos) | received | dropped | lost | kernel drops "
          "| poses | scans | no pose | CPU s | CPU % |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['speed']:g}x | {r['achieved_x']:.2f}x | {r['sent_data'] + r['sent_position']} "
              f"| {r.get('received', '?')} | {r.get('dropped', '?')} | {r.get('lost', '?')} "
              f"| {r['kernel_drops']} | {r['odometry_poses']} | {r.get('scans', '?')} "
              f"| {r['scans_no_pose']} | {r['cpu_s']} | {r['cpu_percent']} |")


def sample(pid, t0):
    return {"elapsed_s": round(time.monotonic() - t0, 1),
            "rss_kib": status_field(pid, "VmRSS"),
            "rss_anon_kib": status_field(pid, "RssAnon"),
            "fds": len(os.listdir(f"/proc/{pid}/fd")),
            "threads": status_field(pid, "Threads")}


def rss_slope_kib_per_min(samples):
    """Least-squares slope of VmRSS over time, from the first sample on."""
    n = len(samples)
    ts = [s["elapsed_s"] / 60.0 for s in samples]
    rs = [s["rss_kib"] for s in samples]
    mt, mr = sum(ts) / n, sum(rs) / n
    var = sum((t - mt) ** 2 for t in ts)
    return sum((t - mt) * (r - mr) for t, r in zip(ts, rs)) / var if var > 0 else 0.0


def soak_verdict(samples):
    first, rest = samples[0], samples[1:]
    if not rest:
        return "too short (one sample)"
    growth = max(s["rss_kib"] for s in rest) - first["rss_kib"]
    trend = f"RSS trend {rss_slope_kib_per_min(samples):+.0f} KiB/min"
    problems = []
    if growth > RSS_GROWTH_LIMIT_KIB:
        problems.append(f"RSS grew {growth / 1024:.1f} MiB")
    if max(s["fds"] for s in rest) > first["fds"]:
        problems.append("open descriptors grew")
    if max(s["threads"] for s in rest) > first["threads"]:
        problems.append("threads grew")
    if problems:
        return "growing: " + ", ".join(problems) + f" ({trend})"
    return (f"flat: RSS within {growth / 1024:+.1f} MiB of the first sample ({trend}), "
            f"{first['fds']} descriptors, {first['threads']} threads throughout")


def run_soak(args):
    root, bin_dir, out, sim = setup(args, "soak-locked" if args.lock_memory else "soak")
    ports, statsd, daemon = start_daemon(root, bin_dir, out, "run", args.lock_memory)
    player = subprocess.Popen(play_command(bin_dir, sim, ports, 1, []),
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    t0, samples = time.monotonic(), []
    end = t0 + args.minutes * 60.0
    with open(out / "soak.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["elapsed_s", "rss_kib", "rss_anon_kib", "fds", "threads",
                                               "packets_received", "scans"])
        writer.writeheader()
        while True:
            next_at = t0 + args.interval_s * (len(samples) + 1)
            if next_at > end + 1e-6:
                break
            time.sleep(max(0.0, next_at - time.monotonic()))
            if player.poll() is not None:
                sys.exit(f"load_soak: sightline play stopped early:\n{player.stdout.read()}")
            s = sample(daemon.pid, t0)
            s["packets_received"] = statsd.counter("packets.received")
            s["scans"] = statsd.counter("scans")
            samples.append(s)
            writer.writerow(s)
            f.flush()
            print(f"  {s}", flush=True)
    # SIGTERM, not SIGINT: `sightline play` keeps the default dispositions, and a shell that
    # starts this script in the background has set SIGINT to ignored (the player kept playing).
    player.send_signal(signal.SIGTERM)
    player.wait()
    final = daemon.stop()
    statsd.close()
    verdict = soak_verdict(samples)
    summary = {"minutes": args.minutes, "lock_memory": args.lock_memory, "interval_s": args.interval_s, "samples": len(samples),
               "final": final, "verdict": verdict,
               "load_average": os.getloadavg()[0], "cpus": os.cpu_count()}
    (out / "soak.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"\nsoak: {len(samples)} samples in {out / 'soak.csv'}; daemon at the end: {final}")
    print(f"verdict: {verdict}")
    return 0 if verdict.startswith("flat") else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("command", choices=["load", "soak"])
    p.add_argument("--root", required=True, help="source tree (config/ and out/)")
    p.add_argument("--bin", required=True, help="folder with sightline and sightlined")
    p.add_argument("--mission-s", type=float, default=60.0, help="simulated mission length")
    p.add_argument("--rates", type=float, nargs="+", default=[1.0, 10.0, 20.0])
    p.add_argument("--duration-s", type=float, default=60.0, help="load: seconds per rate")
    p.add_argument("--metrics-wait-s", type=float, default=1.5)
    p.add_argument("--minutes", type=float, default=60.0, help="soak: length")
    p.add_argument("--interval-s", type=float, default=60.0, help="soak: sampling period")
    p.add_argument("--lock-memory", action="store_true",
                   help="soak: keep threads.lock_memory (needs CAP_IPC_LOCK): every mapped page "
                        "is resident from the start, so RSS growth is new memory only")
    args = p.parse_args()
    if args.command == "load":
        run_load(args)
        return 0
    return run_soak(args)


if __name__ == "__main__":
    sys.exit(main())
