"""The ParaView plugin's figures for docs/benchmarks.md (run by Testing/Benchmarks/run.sh where
build-paraview/ exists):

    /usr/bin/python3 Testing/Benchmarks/paraview_ranks.py --build build --plugin-build build-paraview

1. TFD Design File -> TFD Degenerate Points on an 8192 x 8192 field of the default design, under
   pvbatch on 1, 2 and 4 (oversubscribed) MPI ranks, one thread each (VTK_SMP_MAX_THREADS=1, so
   ranks are the only parallelism): the time from the update to the points gathered on the first
   rank, best of a few, and each rank's peak memory (its maximum resident set). 16384 x 16384
   per rank is that memory per point of a rank's piece, times a quarter of 16384^2 points.
2. The plugin's filters in pvbatch against the standalone build's in /usr/bin/python3 (`import
   tfd`), the same pipeline on the same 4096 x 4096 field, in the same run: the ratio.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DESIGN = os.path.join(ROOT, "Data", "Designs", "default.json")

PLUGIN_SCRIPT = r'''
import json, resource, sys, time
import tfd_paraview
tfd_paraview.load_plugin()
from paraview import simple, servermanager
n, repeats, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
best = None
for r in range(repeats):
    field = simple.TFDDesignFile(FileName=sys.argv[4], Resolution=[n, n])
    points = simple.TFDDegeneratePoints(Input=field)
    start = time.perf_counter()
    found = servermanager.Fetch(points)
    elapsed = time.perf_counter() - start
    best = elapsed if best is None else min(best, elapsed)
    count = found.GetNumberOfPoints()
    simple.Delete(points)
    simple.Delete(field)
with open(out, "w") as f:
    json.dump({"seconds": best, "points": count}, f)
'''

STANDALONE_SCRIPT = r'''
import json, sys, time
import tfd
n, repeats, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
best = None
for r in range(repeats):
    reader = tfd.tfdDesignReader(FileName=sys.argv[4], Resolution=(n, n))
    points = tfd.tfdDegeneratePoints()
    points.SetInputConnection(reader.GetOutputPort())
    start = time.perf_counter()
    points.Update()
    elapsed = time.perf_counter() - start
    best = elapsed if best is None else min(best, elapsed)
    count = points.GetOutput().GetNumberOfPoints()
with open(out, "w") as f:
    json.dump({"seconds": best, "points": count}, f)
'''


def run(command, env):
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit("%s failed:\n%s%s" % (" ".join(command), done.stdout, done.stderr))
    return done


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--plugin-build", default=os.path.join(ROOT, "build-paraview"))
    parser.add_argument("--size", type=int, default=8192)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    pv = os.path.join(args.plugin_build, "python3-paraview", "usr", "lib", "python3", "dist-packages")
    env = dict(os.environ, PYTHONPATH=pv + os.pathsep + os.path.join(ROOT, "Utilities", "paraview"),
               TFD_PARAVIEW_PLUGIN=os.path.join(args.plugin_build, "lib", "paraview-5.11", "plugins",
                                                "TFD", "TFD.so"),
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", VTK_SMP_MAX_THREADS="1")
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "plugin.py")
        with open(script, "w") as f:
            f.write(PLUGIN_SCRIPT)
        standalone = os.path.join(tmp, "standalone.py")
        with open(standalone, "w") as f:
            f.write(STANDALONE_SCRIPT)
        load = os.getloadavg()[0]
        rows = []
        for ranks in (1, 2, 4):
            out = os.path.join(tmp, "r%d.json" % ranks)
            command = ["mpiexec", "-n", str(ranks), "--oversubscribe", "/usr/bin/time", "-f", "RSS %M",
                       "pvbatch", script, str(args.size), str(args.repeats), out, DESIGN]
            done = run(command, env)
            rss = [int(line.split()[1]) for line in done.stderr.splitlines() if line.startswith("RSS ")]
            with open(out) as f:
                result = json.load(f)
            rows.append((ranks, result["seconds"], result["points"], max(rss) / 1024.0))
        one = rows[0][1]
        print("| ranks | field + points, s | speed-up | points | peak memory per rank, MiB |")
        print("|---|---|---|---|---|")
        for ranks, seconds, count, mib in rows:
            print("| %d%s | %.2f | %.2fx | %d | %.0f |" % (ranks, " (oversubscribed)" if ranks > 2 else "",
                                                          seconds, one / seconds, count, mib))
        # Memory per point of a piece, from the 2-rank run, and what a 16384^2 piece of 4 needs.
        base = run(["mpiexec", "-n", "2", "--oversubscribe", "/usr/bin/time", "-f", "RSS %M", "pvbatch", script,
                    "64", "1", os.path.join(tmp, "base.json"), DESIGN], env)
        base_rss = max(int(l.split()[1]) for l in base.stderr.splitlines() if l.startswith("RSS ")) / 1024.0
        per_point = (rows[1][3] - base_rss) / (args.size * args.size / 2.0)
        print("16384^2 on 4 ranks: about %.1f GiB per rank (%.0f bytes per point of a piece, over %.0f MiB of ParaView)"
              % ((base_rss + per_point * 16384 * 16384 / 4) / 1024.0, per_point * 2 ** 20, base_rss))
        # The plugin against the standalone build, one process, default threads, same input.
        env_threads = dict(env)
        env_threads.pop("VTK_SMP_MAX_THREADS")
        size = 4096
        run(["pvbatch", script, str(size), "3", os.path.join(tmp, "pv.json"), DESIGN], env_threads)
        sa_env = dict(os.environ, PYTHONPATH=os.path.join(args.build, "lib", "python3.11", "dist-packages"))
        run(["/usr/bin/python3", standalone, str(size), "3", os.path.join(tmp, "sa.json"), DESIGN], sa_env)
        with open(os.path.join(tmp, "pv.json")) as f:
            pvr = json.load(f)
        with open(os.path.join(tmp, "sa.json")) as f:
            sar = json.load(f)
        print("%d^2 field + points: plugin in pvbatch %.2f s, standalone %.2f s: %.2fx (%d and %d points)"
              % (size, pvr["seconds"], sar["seconds"], pvr["seconds"] / sar["seconds"], pvr["points"], sar["points"]))
        print("load average at the start: %.1f" % load)


if __name__ == "__main__":
    main()
