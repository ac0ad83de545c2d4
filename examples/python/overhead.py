"""How much of a vectorised call is spent outside the Rust solver: ``coated_contact.normal``
on arrays of 1000 designs, the wall time of the whole Python call against the wall time of
the parallel solve measured inside Rust (``_query_timed`` returns both).

    python examples/python/overhead.py [--designs 1000] [--repeat 5] [--threads N]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import coated_contact as cc
from coated_contact import _query_timed


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--designs", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=None)
    args = ap.parse_args()
    rng = np.random.default_rng(1)
    n = args.designs
    mu = rng.uniform(0.2, 5.0, n)
    a = rng.uniform(0.5, 12.0, n)
    best = None
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        out, inside = _query_timed(
            "normal", mu_ratio=mu, nu1=0.25, nu0=0.3, a_over_h=a, tolerance=1e-8,
            method="nystrom", threads=args.threads,
        )
        total = time.perf_counter() - t0
        assert np.isfinite(out["c1"]).all()
        if best is None or total < best[0]:
            best = (total, inside)
    total, inside = best
    print(
        f"{n} normal designs: {total:.3f} s per call, {inside:.3f} s in the Rust solve, "
        f"{100 * (total - inside) / total:.2f} % outside ({1e3 * total / n:.2f} ms per design, "
        f"threads={args.threads or 'all'})"
    )
    # the public function adds only its argument checks to that call
    t0 = time.perf_counter()
    cc.normal(mu, 0.25, 0.3, a, threads=args.threads)
    print(f"coated_contact.normal on the same arrays: {time.perf_counter() - t0:.3f} s")


if __name__ == "__main__":
    main()
