"""Batch throughput with 1 and 2 Dask workers on the same recordings, in one run.

    .venv/bin/python benchmarks/batch_scaling.py [--drives 8] [--duration 10] [--workers 1,2] [--repeat 2] [RECORDING ...]

Without recordings it writes synthetic take-over drives (situ.synthetic) to a temporary directory.
Prints the time and frames/s per worker count and the speed-up; exits 1 if the speed-up of the
largest worker count over the smallest is below --min-speedup (default: none).
Same as `situ batch RECORDING... --bench`.
"""

from __future__ import annotations

import argparse
import sys
import tempfile


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("inputs", nargs="*", help="recordings (default: synthetic drives)")
    p.add_argument("--drives", type=int, default=8, help="synthetic drives (default 8)")
    p.add_argument("--duration", type=float, default=10.0, help="seconds per synthetic drive at 10 Hz (default 10)")
    p.add_argument("--workers", default="1,2", help="worker counts (default 1,2)")
    p.add_argument("--repeat", type=int, default=2, help="alternate the worker counts this often, keep the best")
    p.add_argument("--min-speedup", type=float, default=None, help="fail below this speed-up")
    args = p.parse_args(argv)

    from situ.batch import bench_scaling
    from situ.synthetic import write_study

    counts = tuple(int(x) for x in args.workers.split(","))
    with tempfile.TemporaryDirectory(prefix="situ-batch-bench-") as tmp:
        inputs = args.inputs or [str(q) for q in write_study(tmp, args.drives, duration=args.duration)]
        print(f"{len(inputs)} recordings; worker counts {counts}", flush=True)
        result = bench_scaling(inputs, workers=counts, repeat=args.repeat)
    runs = result["runs"]
    print(f"measured: the wall time of a batch of {len(inputs)} recordings on {runs[-1]['workers']} local workers, "
          f"against {runs[0]['workers']}: {result['speedup']:.2f}x (best of {args.repeat} alternations)")
    if args.min_speedup is not None and result["speedup"] < args.min_speedup:
        print(f"speed-up {result['speedup']:.2f}x is below {args.min_speedup}x", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
