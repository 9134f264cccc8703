#!/usr/bin/env python3
"""Runs a command and prints LABEL, its wall time, its CPU time (user + system) and its peak
resident memory (getrusage RUSAGE_CHILDREN ru_maxrss), for the shell benches of long takes
(bench/stream_bench.sh, bench/solve_stream_bench.sh). Exits with the command's exit code.

    bench/measure_child.py LABEL COMMAND...
"""
import resource
import subprocess
import sys
import time

label, command = sys.argv[1], sys.argv[2:]
start = time.monotonic()
done = subprocess.run(command, stdout=subprocess.DEVNULL)
wall = time.monotonic() - start
usage = resource.getrusage(resource.RUSAGE_CHILDREN)
peak_mb = usage.ru_maxrss / 1024.0  # kB on Linux
cpu = usage.ru_utime + usage.ru_stime
print(f"{label:<38} {wall:8.1f} s wall {cpu:8.1f} s CPU {peak_mb:8.1f} MB peak RSS" +
      ("" if done.returncode == 0 else f"  (exit {done.returncode})"), flush=True)
sys.exit(done.returncode)
