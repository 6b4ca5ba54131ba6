#!/usr/bin/env python3
"""How the cost of meshing and verifying grows (issue #25 (4)): the unit square refined by
`ruppert` at κ = 20.7° with --max-area A for A = 2e-5, 2e-6, 2e-7 (about 10^5, 10^6 and 10^7
triangles), each run and its `drlab verify --min-angle 20.7` timed as whole processes
(/usr/bin/time: wall seconds, peak resident memory), per triangle.

    python3 experiments/scale.py [--drlab build/drlab] [--out results/scale] [--areas 2e-5,2e-6,2e-7]

Writes OUT/scale.json (schema drlab.scale/1: one row per area, with the commands run) and
OUT/scale.md (the table the README quotes). Exits 1 when a run does not end `ok` or its
verification fails, 2 on bad arguments. The 10^7 run takes about a minute to mesh and a few to
verify on this project's 2-core machine and needs a few GiB (the table says how many).
"""
import argparse
import json
import os
import subprocess
import sys
import time

SQUARE = """# The unit square, written by experiments/scale.py.
4 2 0 1
1 0 0 1
2 1 0 1
3 1 1 1
4 0 1 1
4 1
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
0
"""


def timed(cmd):
    """Runs cmd under /usr/bin/time; returns (exit status, wall s, peak RSS bytes, stderr tail)."""
    full = ["/usr/bin/time", "-f", "drlab-scale-time %e %M"] + cmd
    p = subprocess.run(full, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall, rss = None, None
    lines = p.stderr.strip().splitlines()
    for line in lines:
        if line.startswith("drlab-scale-time "):
            _, w, m = line.split()
            wall, rss = float(w), int(m) * 1024
    return p.returncode, wall, rss, "\n".join(lines[-5:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--out", default="results/scale")
    ap.add_argument("--areas", default="2e-5,2e-6,2e-7")
    a = ap.parse_args()
    try:
        areas = [float(x) for x in a.areas.split(",")]
        if not areas or any(not (x > 0) for x in areas):
            raise ValueError
    except ValueError:
        print("scale.py: --areas takes positive numbers separated by commas", file=sys.stderr)
        return 2
    if not os.access(a.drlab, os.X_OK):
        print(f"scale.py: {a.drlab} is not an executable (build it: bash scripts/build.sh)", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    square = os.path.join(a.out, "unit-square.poly")
    with open(square, "w") as f:
        f.write(SQUARE)
    rows, status = [], 0
    for area in areas:
        run_dir = os.path.join(a.out, f"square-{area:g}")
        mesh_cmd = [a.drlab, "mesh", square, "--engine", "ruppert", "--min-angle", "20.7", "--order", "shortest-edge", "--max-area", repr(area),
                    "--max-steiner", "100000000", "--time-limit", "7200", "--quiet", "--out", run_dir]
        rc, mesh_s, mesh_rss, tail = timed(mesh_cmd)
        if rc != 0:
            print(f"scale.py: {' '.join(mesh_cmd)} exited {rc}:\n{tail}", file=sys.stderr)
            return 1
        with open(os.path.join(run_dir, "run.json")) as f:
            run = json.load(f)
        verify_cmd = [a.drlab, "verify", os.path.join(run_dir, "domain.poly"), os.path.join(run_dir, "mesh"),
                      "--min-angle", "20.7", "--out", os.path.join(run_dir, "verify.json")]
        vrc, verify_s, verify_rss, vtail = timed(verify_cmd)
        triangles = run["counts"]["output_triangles"]
        row = {
            "max_area": area,
            "status": run["status"],
            "triangles": triangles,
            "vertices": run["counts"]["output_vertices"],
            "mesh_s": mesh_s,
            "mesh_peak_rss_bytes": mesh_rss,
            "mesh_us_per_triangle": 1e6 * mesh_s / triangles,
            "mesh_bytes_per_triangle": mesh_rss / triangles,
            "mesh_stages_s": run["timings_s"],
            "verify_exit": vrc,
            "verify_s": verify_s,
            "verify_peak_rss_bytes": verify_rss,
            "verify_us_per_triangle": 1e6 * verify_s / triangles,
            "verify_bytes_per_triangle": verify_rss / triangles,
            "verify_over_mesh": verify_s / mesh_s,
            "commands": [mesh_cmd, verify_cmd],
        }
        rows.append(row)
        print(f"scale: area {area:g}: {triangles} triangles, mesh {mesh_s:.2f} s {mesh_rss / 2**20:.0f} MiB, "
              f"verify {verify_s:.2f} s {verify_rss / 2**20:.0f} MiB (exit {vrc})", flush=True)
        if run["status"] != "ok" or vrc != 0:
            print(f"scale.py: area {area:g}: status {run['status']}, verify exit {vrc}\n{vtail}", file=sys.stderr)
            status = 1
    out = {"schema": "drlab.scale/1",
           "what": "unit square, ruppert at kappa 20.7 deg with --max-area; whole processes under /usr/bin/time",
           "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "rows": rows}
    with open(os.path.join(a.out, "scale.json"), "w") as f:
        json.dump(out, f, indent=1)
    with open(os.path.join(a.out, "scale.md"), "w") as f:
        f.write("| max area | triangles | mesh s | mesh MiB | mesh µs/triangle | mesh B/triangle | verify s | "
                "verify MiB | verify µs/triangle | verify / mesh |\n")
        f.write("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
        for r in rows:
            f.write(f"| {r['max_area']:g} | {r['triangles']:,} | {r['mesh_s']:.2f} | {r['mesh_peak_rss_bytes'] / 2**20:.0f} | "
                    f"{r['mesh_us_per_triangle']:.2f} | {r['mesh_bytes_per_triangle']:.0f} | {r['verify_s']:.2f} | "
                    f"{r['verify_peak_rss_bytes'] / 2**20:.0f} | {r['verify_us_per_triangle']:.2f} | "
                    f"{r['verify_over_mesh']:.2f} |\n")
    return status


if __name__ == "__main__":
    sys.exit(main())
