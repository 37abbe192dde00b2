"""Whole `tfd field` and `tfd topology` processes against their maths alone, in one run.

For each grid (2048^2 and 4096^2 by default) it times, in the same minutes:
- sampling and detection alone, in process (tfdBenchFieldFiles);
- the choice of the default encoding: the 2048^2 field written and flushed, and read back, raw
  against VTK's LZ4 compressor, in process (tfdBenchFieldFiles);
- `tfd field` on the default design as a whole process, writing the default file (raw) and a
  zlib file (--compress);
- `tfd topology` of each file, as a whole process;
- with --before TFD, the same two commands of another tfd build (earlier versions wrote zlib and
  base64 files);
- the disk: the raw file's bytes written and flushed (fsync, as tfd's atomic saves do) by
  this script.
Each is run --repeat times (the --before build once) and the fastest kept. It prints markdown
tables: the times, the ratios of the zlib processes over the default ones, and the targets
(a whole process within 3 times its maths plus the disk's time for the raw bytes). Files go to
a temporary directory (--dir, default the system's) and are deleted as soon as they are timed.

Usage: field_files.py --build BUILD [--before OLD_TFD] [--grids 2048 4096] [--repeat N]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DESIGN = os.path.join(ROOT, "Data", "Designs", "default.json")
DEFAULT = "default (raw)"


def seconds(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def in_process(bench, grids):
    """Seconds of DefaultDesign/sample and /detect for each grid, and of FieldFile/write and
    /read for each codec ("raw", "lz4"), by name: {("sample", 2048): s, ("write", "lz4"): s}."""
    out = subprocess.run([bench, "--benchmark_format=json"], check=True, capture_output=True,
                         text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        group, what, grid = b["run_name"].split("/")[:3]
        n = int(grid.split(":")[1])
        scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b["time_unit"]]
        if group == "FieldFile":
            lz4 = b["run_name"].split("/")[3] == "lz4:1"
            times[(what, "lz4" if lz4 else "raw")] = b["real_time"] * scale
        elif n in grids:
            times[(what, n)] = b["real_time"] * scale
    return times


def disk_seconds(directory, size):
    """Writes size bytes in 8 MiB blocks and flushes them, as a field file is written."""
    path = os.path.join(directory, "disk.bin")
    block = os.urandom(8 << 20)
    start = time.perf_counter()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        left = size
        while left > 0:
            left -= os.write(fd, block[:min(left, len(block))])
        os.fsync(fd)
    finally:
        os.close(fd)
    elapsed = time.perf_counter() - start
    os.remove(path)
    return elapsed


def time_grid(n, encodings, work, repeat, before):
    """{encoding: (field seconds, topology seconds, file bytes)} and the disk's seconds for the
    raw bytes, each the fastest of `repeat` runs (the `before` program's: of one)."""
    results, disk = {}, None
    for run in range(repeat):
        for name, program, options in encodings:  # interleaved: the same drift for all
            if program == before and run > 0:
                continue  # the slow reference runs once
            path = os.path.join(work, f"field{n}.vti")
            write = seconds([program, "field", DESIGN, "-o", path, "--resolution", str(n),
                             str(n), *options])
            size = os.path.getsize(path)
            read = seconds([program, "topology", path])
            os.remove(path)
            best = results.get(name, (write, read, size))
            results[name] = (min(write, best[0]), min(read, best[1]), size)
        once = disk_seconds(work, results[DEFAULT][2])
        disk = once if disk is None else min(disk, once)
    return results, disk


def print_tables(maths, rows):
    print("| 2048^2 field, in process | raw | LZ4 | LZ4 / raw |")
    print("|---|---|---|---|")
    for what in ("write", "read"):
        raw, lz4 = maths[(what, "raw")], maths[(what, "lz4")]
        print(f"| {what} | {raw:.2f} s | {lz4:.2f} s | {lz4 / raw:.2f} |")
    print()
    print("| grid | file | size | tfd field | tfd topology |")
    print("|---|---|---|---|---|")
    for n, results, disk in rows:
        print(f"| {n}^2 | sampling / detection alone | | {maths[('sample', n)]:.2f} s | "
              f"{maths[('detect', n)]:.2f} s |")
        for name, (write, read, size) in results.items():
            print(f"| {n}^2 | {name} | {size / 1e6:.0f} MB | {write:.2f} s | {read:.2f} s |")
        raw = results[DEFAULT][2]
        print(f"| {n}^2 | disk: the raw bytes written and flushed | {raw / 1e6:.0f} MB | "
              f"{disk:.2f} s ({raw / disk / 1e6:.0f} MB/s) | |")
    ratios, targets = [], []
    for n, results, disk in rows:
        write, read, _ = results[DEFAULT]
        ratios += [f"| {n}^2 | {name} | {results[name][0] / write:.1f} | "
                   f"{results[name][1] / read:.1f} |" for name in results if name != DEFAULT]
        field_target = 3 * maths[("sample", n)] + disk
        topology_target = 3 * maths[("detect", n)] + disk
        targets.append(f"| {n}^2 | 3 x alone + disk | {write:.2f} s <= {field_target:.2f} s: "
                       f"{'met' if write <= field_target else 'missed'} | {read:.2f} s <= "
                       f"{topology_target:.2f} s: "
                       f"{'met' if read <= topology_target else 'missed'} |")
    for title, lines in (("over the default", ratios), ("target", targets)):
        print()
        print(f"| grid | {title} | tfd field | tfd topology |")
        print("|---|---|---|---|")
        print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--before", help="another tfd executable to time the same way")
    parser.add_argument("--grids", type=int, nargs="+", default=[2048, 4096],
                        choices=[2048, 4096])
    parser.add_argument("--repeat", type=int, default=2,
                        help="runs of each process and of the disk (the --before build's: one); "
                             "the tables show the fastest")
    parser.add_argument("--dir", help="where the files go (default: a temporary directory)")
    args = parser.parse_args()
    tfd = os.path.join(args.build, "bin", "tfd")
    bench = os.path.join(args.build, "bin", "tfdBenchFieldFiles")
    encodings = [(DEFAULT, tfd, []), ("--compress", tfd, ["--compress"])]
    if args.before:
        encodings.append(("before (zlib, base64)", args.before, []))

    maths = in_process(bench, args.grids)
    work = tempfile.mkdtemp(prefix="tfd-field-files-", dir=args.dir)
    rows = []
    try:
        for n in args.grids:
            rows.append((n, *time_grid(n, encodings, work, args.repeat, args.before)))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print_tables(maths, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
