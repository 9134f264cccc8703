#!/usr/bin/python3
"""Test vectors for reconstruct/butterworth.h: SciPy's butter + lfilter_zi + filtfilt.

Run with Debian's SciPy (apt-get install python3-scipy; 1.10.1 made the committed file):
    /usr/bin/python3 tests/data/make_butterworth_scipy.py /work/shared/data > tests/data/butterworth_scipy.json
The real trajectory is R.Heel of trc/rajagopal_motion_capture_walk.trc (opensim-models, CC BY 3.0),
its first 238 frames at 100 Hz, in metres. CI does not run Python; the JSON is committed.
"""
import json
import sys

import numpy as np
import scipy
from scipy import signal


def read_trc_marker(path, name):
    rows = open(path).read().splitlines()
    names = rows[3].split("\t")
    column = names.index(name)  # Frame#, Time, then a name every third cell
    out = []
    for line in rows[5:]:
        cells = line.split("\t")
        if len(cells) < column + 3 or not cells[0].strip():
            continue
        out.append([float(c) / 1000.0 for c in cells[column:column + 3]])
    return np.array(out)


def case(name, x, order, cutoff_hz, rate_hz, padlen=None):
    b, a = signal.butter(order, cutoff_hz / (rate_hz / 2.0))
    y = signal.filtfilt(b, a, x, padlen=padlen)
    return {"name": name, "order": order, "cutoff_hz": cutoff_hz, "rate_hz": rate_hz,
            "padlen": -1 if padlen is None else padlen, "b": b.tolist(), "a": a.tolist(),
            "zi": signal.lfilter_zi(b, a).tolist(), "x": list(map(float, x)),
            "y": y.tolist()}


def main():
    shared = sys.argv[1]
    rng = np.random.default_rng(20261217)
    rate = 240.0
    t = np.arange(240) / rate
    synthetic = (0.3 * np.sin(2 * np.pi * 1.3 * t) + 0.05 * np.sin(2 * np.pi * 17.0 * t) + 1.0 +
                 0.002 * rng.standard_normal(t.size))
    cases = []
    for order in (1, 2, 3, 4):
        for cutoff in (6.0, 12.0, 50.0):
            cases.append(case("synthetic_N%d_%g_Hz" % (order, cutoff), synthetic, order, cutoff, rate))
    # A short run: one sample longer than the default padding of order 2 (3 * 3 = 9).
    cases.append(case("short_10_N2_6_Hz", synthetic[:10], 2, 6.0, rate))
    # MATLAB's padding 3 * (max(len(a), len(b)) - 1) given explicitly.
    cases.append(case("synthetic_N2_6_Hz_padlen6", synthetic, 2, 6.0, rate, padlen=6))
    heel = read_trc_marker(shared + "/trc/rajagopal_motion_capture_walk.trc", "R.Heel")
    for axis, label in enumerate("xyz"):
        cases.append(case("walk_R.Heel_%s_N2_6_Hz" % label, heel[:, axis], 2, 6.0, 100.0))
    cases.append(case("walk_R.Heel_z_N4_10_Hz", heel[:, 2], 4, 10.0, 100.0))
    json.dump({"scipy": scipy.__version__, "cases": cases}, sys.stdout, indent=None)
    sys.stdout.write("\n")


main()
