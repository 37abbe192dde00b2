"""The plugin's distributed run and its cost against the standalone build (docs/benchmarks.md).

    python3 Testing/Benchmarks/paraview_ranks.py [--resolution N] [--ranks 1 2 4] [--serial M] [--standalone BUILD]

With /usr/bin/python3, from the project's root, after both builds (build/ and build-paraview/,
docs/paraview.md): TFD Design File -> TFD Degenerate Points on an N x N grid of
Data/Designs/default.json under `mpiexec -n R pvbatch` for each R (the slowest rank's seconds,
the largest peak resident memory of a rank, and from it the bytes per point and what a 16384^2
field needs per rank on 4 ranks); then, on an M x M grid, the same two filters in pvpython against
the standalone build's (`import tfd`, build/lib/python3.11/dist-packages) in one process each,
first update and a second one after the field is modified.
Threads: TFD's pool shares the machine's cores among the ranks (1 rank x 2 threads, 2 ranks x 1
thread on 2 cores: the same total); `--threads T` runs every rank with T (TFD_NUM_THREADS).
Prints a markdown table with the load average.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DESIGN = os.path.join(ROOT, "Data", "Designs", "default.json")
PV = os.path.join(ROOT, "build-paraview")
PV_PYTHONPATH = os.path.join(PV, "python3-paraview", "usr", "lib", "python3", "dist-packages")


def worker(mode, n):
    """One process (a rank under pvbatch): the seconds of field + points and the peak memory."""
    if mode == "standalone":
        import tfd
        field = tfd.tfdDesignReader()
        points = tfd.tfdDegeneratePoints()
        points.SetInputConnection(field.GetOutputPort())
        field.SetFileName(DESIGN)
        field.SetResolution(n, n)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        start = time.perf_counter()
        points.Update()
        seconds = time.perf_counter() - start
        count, rank = points.GetOutput().GetNumberOfPoints(), 0
        field.Modified()  # the second update, as in pvpython below
        start = time.perf_counter()
        points.Update()
        raw = time.perf_counter() - start
    else:
        sys.path.insert(0, os.path.join(ROOT, "Utilities", "paraview"))
        import tfd_paraview
        tfd_paraview.load_plugin()
        from paraview import servermanager, simple
        field = simple.TFDDesignFile(FileName=DESIGN)
        field.Resolution = [n, n]
        points = simple.TFDDegeneratePoints(Input=field, Tensors=tfd_paraview.TENSORS)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        start = time.perf_counter()
        points.UpdatePipeline()
        seconds = time.perf_counter() - start
        count = points.GetDataInformation().GetNumberOfPoints()
        raw = None
        if mode == "pvpython":  # the filters' own Update, without ParaView's data information
            field.GetClientSideObject().Modified()
            start = time.perf_counter()
            points.GetClientSideObject().Update()
            raw = time.perf_counter() - start
        from paraview.modules.vtkRemotingCore import vtkProcessModule
        rank = vtkProcessModule.GetProcessModule().GetPartitionId()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    print("TFDBENCH " + json.dumps({"rank": rank, "seconds": seconds, "rss": rss,
                                         "grown": rss - before, "points": count,
                                         "raw": raw}),
          flush=True)


def children_cpu():
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def run(command, env=None):
    cpu = children_cpu()
    out = subprocess.run(command, env=env, capture_output=True, text=True, timeout=1800)
    cpu = children_cpu() - cpu  # every rank's threads, start-up included
    rows = [json.loads(line[9:]) for line in out.stdout.splitlines() if line.startswith("TFDBENCH ")]
    if out.returncode or not rows:
        sys.exit("paraview_ranks.py: %s failed:\n%s%s" % (command[0], out.stdout, out.stderr))
    return {"seconds": max(r["seconds"] for r in rows), "rss": max(r["rss"] for r in rows),
            "grown": max(r["grown"] for r in rows),
            "points": max(r["points"] for r in rows), "raw": rows[0]["raw"], "cpu": cpu}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=8192)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--serial", type=int, default=2048, help="the grid of the pvpython/standalone pair")
    parser.add_argument("--threads", type=int, help="threads per rank (default: the cores shared)")
    parser.add_argument("--standalone", default=os.path.join(ROOT, "build"),
                        help="the standalone build (default build/)")
    parser.add_argument("--worker", nargs=2, metavar=("MODE", "N"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        return worker(args.worker[0], int(args.worker[1]))
    me = os.path.abspath(__file__)
    env = dict(os.environ, PYTHONPATH=PV_PYTHONPATH, OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    if args.threads:
        env["TFD_NUM_THREADS"] = str(args.threads)
    cores = os.cpu_count()
    load = os.getloadavg()
    n = args.resolution
    print("%d x %d, load average %.1f %.1f %.1f\n" % (n, n, *load))
    print("| run | threads per rank | seconds | vs 1 rank | CPU s, all ranks and start-up | peak MB per rank | of which the pipeline | bytes per point |")
    print("|---|---|---|---|---|---|---|---|")
    one = None
    per_point = None
    base = None
    for r in args.ranks:
        got = run(["mpiexec", "-n", str(r), "pvbatch", me, "--worker", "pvbatch", str(n)], env)
        one = one or got["seconds"]
        bytes_per_point = got["grown"] * r / (n * n)
        base = base or got["rss"] - got["grown"]
        per_point = per_point or got["grown"] / (n * n)
        print("| pvbatch, %d rank%s | %d | %.1f | %.2fx | %.1f | %.0f | %.0f | %.0f |" % (
            r, "s" if r > 1 else "", args.threads or max(1, cores // r), got["seconds"],
            one / got["seconds"], got["cpu"], got["rss"] / 2**20,
            got["grown"] / 2**20, bytes_per_point))
    print("\n16384^2 on 4 ranks: about %.1f GB per rank (%.0f MB before the pipeline + "
          "the 1-rank bytes per point x 16384^2 / 4)" % (
              (base + per_point * 16384 * 16384 / 4) / 1e9, base / 2**20))
    m = args.serial
    pv = run([os.path.join(PV, "python3-paraview", "usr", "bin", "pvpython"), me, "--worker", "pvpython", str(m)], env)
    tfd_env = dict(os.environ, PYTHONPATH=os.path.join(args.standalone, "lib", "python3.11", "dist-packages"))
    if args.threads:
        tfd_env["TFD_NUM_THREADS"] = str(args.threads)
    alone = run([sys.executable, me, "--worker", "standalone", str(m)], tfd_env)
    print("\n%d x %d, %d and %d points: pvpython's UpdatePipeline (with ParaView's data information) "
          "%.2f s, standalone's first Update %.2f s: ratio %.2f; after the field is modified, the "
          "filters' Update in pvpython %.2f s, standalone %.2f s: ratio %.2f" % (
              m, m, pv["points"], alone["points"], pv["seconds"], alone["seconds"],
              pv["seconds"] / alone["seconds"], pv["raw"], alone["raw"], pv["raw"] / alone["raw"]))

if __name__ == "__main__":
    main()
