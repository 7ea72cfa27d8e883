"""Points per second of an envelope sweep: locally (rayon, `threads` threads) and on a Dask
LocalCluster (`workers` processes of one thread each), and the overhead of the distributed run
per point. Prints the machine's load average next to the figures (timings on a shared machine
are noisy: say so when quoting them).

    python python/benches/envelope_dask.py [ENVELOPE] [--grid] [--workers 2] [--threads 2]

Default: crates/envelope/tests/data/envelope_bisect.toml in grid mode (22 points, Hooke-Jeeves
2 x 1000 evaluations each). Needs the [distributed] extra.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

import shiproute
import shiproute.distributed as sd

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("envelope", nargs="?", default=str(ROOT / "crates/envelope/tests/data/envelope_bisect.toml"))
    ap.add_argument("--grid", action="store_true", default=None, help="grid mode (default for the default envelope)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    from distributed import Client, LocalCluster

    path = Path(a.envelope).resolve()
    d = tomllib.loads(path.read_text())
    if a.grid or (a.grid is None and a.envelope.endswith("envelope_bisect.toml")):
        d["mode"] = "grid"
    base = path.parent

    print(f"load average before: {os.getloadavg()}, {os.cpu_count()} cores")
    t0 = time.perf_counter()
    local = shiproute.envelope(d, base_dir=base, threads=a.threads, quick=a.quick)
    t_local = time.perf_counter() - t0
    n = local["evaluated_points"]
    print(f"local: {n} points in {t_local:.2f} s on {a.threads} threads: {n / t_local:.2f} points/s")

    with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(a.workers)
        t0 = time.perf_counter()
        dist = sd.envelope(d, client, base_dir=base, quick=a.quick)
        t_dist = time.perf_counter() - t0
    assert dist == local, "the distributed sweep differs from the local one"
    print(f"LocalCluster: {n} points in {t_dist:.2f} s on {a.workers} worker processes: {n / t_dist:.2f} points/s (identical result)")
    print(
        f"overhead of the distributed run: {(t_dist - t_local) / n * 1000:.0f} ms per point "
        f"(includes loading the envelope once per worker)"
    )
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
