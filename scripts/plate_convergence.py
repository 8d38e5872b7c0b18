#!/usr/bin/env python3
"""Mesh-convergence study of the truth plant's plate frequencies.

Runs `rtb modes` on a 1 m x 1 m x 5 mm aluminium square (examples/validation/ss_plate_uniform.json with the
thickness and the edges changed) at 8, 16, 32 and 48 elements per side for four boundary conditions and prints
the error of the first six elastic frequencies against the Kirchhoff plate's frequency parameters
lambda = omega a^2 sqrt(rho h / D) (Leissa, Vibration of Plates, NASA SP-160, 1969: simply supported exact
pi^2 (m^2 + n^2); clamped Table 4.23 (refined values); free and cantilevered (clamped along edge 0) for
nu = 0.3), then the observed order log2(e16 / e32) of the worst mode. Mindlin shear and rotary inertia lower
these frequencies by under 0.1 % at a / h = 200. Documented in docs/modes.md.

Usage: scripts/plate_convergence.py [RTB] (default build/bin/rtb), from the repository root.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

RTB = sys.argv[1] if len(sys.argv) > 1 else "build/bin/rtb"
E, NU, H, RHO, A = 70e9, 0.3, 0.005, 2700.0, 1.0
D = E * H**3 / (12 * (1 - NU * NU))
HZ_PER_LAMBDA = math.sqrt(D / (RHO * H)) / (A * A) / (2 * math.pi)
REFERENCE = {
    "simply_supported": [math.pi**2 * s for s in (2, 5, 5, 8, 10, 10)],
    "clamped": [35.985, 73.394, 73.394, 108.22, 131.58, 132.20],
    "free": [13.468, 19.596, 24.270, 34.801, 34.801, 61.093],
    "cantilever": [3.4917, 8.5246, 21.429, 27.331, 31.111, 54.443],
}
EDGES = {
    "simply_supported": ["simply_supported"] * 4,
    "clamped": ["clamped"] * 4,
    "free": ["free"] * 4,
    "cantilever": ["clamped", "free", "free", "free"],
}
DIVISIONS = (8, 16, 32, 48)


def frequencies(description):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(description, f)
        path = f.name
    try:
        out = subprocess.run([RTB, "modes", "--config", path, "--count", "14", "--json"],
                             capture_output=True, text=True, check=True)
    finally:
        os.unlink(path)
    return [m["frequency_hz"] for m in json.loads(out.stdout)["modes"] if m["frequency_hz"] > 0][:6]


def main():
    base = json.load(open("examples/validation/ss_plate_uniform.json"))
    base["plate_materials"]["plate"]["layer"]["thickness_m"] = H
    base["load_cases"], base["probes"] = [], []
    for bc, edges in EDGES.items():
        worst = {}
        for n in DIVISIONS:
            d = json.loads(json.dumps(base))
            d["plates"][0]["edges"], d["plates"][0]["divisions"] = edges, [n, n]
            err = [(f / (r * HZ_PER_LAMBDA) - 1) * 100 for f, r in zip(frequencies(d), REFERENCE[bc])]
            worst[n] = max(err, key=abs)
            print(f"{bc:17s} {n:3d} x {n:<3d} " + " ".join(f"{e:+7.3f}" for e in err) + " %", flush=True)
        print(f"{bc:17s} observed order of the worst mode, 16 -> 32: {math.log2(abs(worst[16] / worst[32])):.2f}")


if __name__ == "__main__":
    main()
