#!/usr/bin/env python3
"""Writes a TRC file that is IN repeated COUNT times, frames renumbered: a long take for the solve's
bounded-memory bench (bench/solve_stream_bench.sh) without reconstructing an hour. Streams line by
line (never holds the file). The header's NumFrames and OrigNumFrames become the new count; the
walk restarts at each repetition, so the solver sees a jump there (a few frames of large motion).

    bench/trc_repeat.py IN.trc COUNT OUT.trc
"""
import sys


def main():
    source, count, target = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    with open(source) as f:
        header = [next(f) for _ in range(5)]
        rows = sum(1 for line in f if line.strip())
    keys = header[1].rstrip("\n").split("\t")
    values = header[2].rstrip("\n").split("\t")
    rate = float(values[keys.index("DataRate")])
    for key in ("NumFrames", "OrigNumFrames"):
        values[keys.index(key)] = str(rows * count)
    header[2] = "\t".join(values) + "\n"
    with open(target, "w") as out:
        out.writelines(header)
        out.write("\n")
        frame = 0
        for _ in range(count):
            with open(source) as f:
                for _ in range(5):
                    next(f)
                for line in f:
                    if not line.strip():
                        continue
                    cells = line.rstrip("\n").split("\t")
                    cells[0] = str(frame + 1)
                    cells[1] = repr(frame / rate)
                    out.write("\t".join(cells) + "\n")
                    frame += 1


if __name__ == "__main__":
    main()
