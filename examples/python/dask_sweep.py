"""A design sweep too large for one machine, on a Dask cluster (``distributed``).

The sweep file is the one ``coated-contact sweep`` reads. Its designs are numbered 0..n-1 in
product order; they are split into partitions of consecutive numbers, each partition is
solved on a worker by ``coated_contact.sweep(text, designs=part)`` (all the worker's cores,
the GIL released), and the parts are joined in design order by ``concat_tables``. Every
design is solved exactly as alone, so the joined table equals the serial sweep row for row.

    python examples/python/dask_sweep.py examples/sweeps/tin_on_steel.toml --out map.csv
    python examples/python/dask_sweep.py SWEEP.toml --scheduler tcp://host:8786 --partitions 64

Without ``--scheduler`` a ``LocalCluster`` of ``--workers`` processes is started.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Dict, List, Optional

import numpy as np

import coated_contact as cc


def partitions(n: int, parts: int) -> List[List[int]]:
    """The design numbers 0..n-1 in ``parts`` runs of consecutive numbers (none empty)."""
    parts = max(1, min(parts, n))
    return [p.tolist() for p in np.array_split(np.arange(n), parts)]


def solve_partition(sweep_text: str, designs: List[int], threads: Optional[int] = None) -> Dict[str, list]:
    """One partition on a worker: the table of those designs."""
    return cc.sweep(sweep_text, designs=designs, threads=threads, out_dir=os.getcwd())


def dask_sweep(client, sweep_text: str, parts: int, threads_per_task: Optional[int] = None) -> Dict[str, list]:
    """The whole sweep on the cluster of ``client``: partitions mapped over the workers, the
    tables joined in design order."""
    n, _ = cc.sweep_axes(sweep_text)
    chunks = partitions(n, parts)
    futures = client.map(
        solve_partition,
        [sweep_text] * len(chunks),
        chunks,
        [threads_per_task] * len(chunks),
        pure=False,
    )
    return cc.concat_tables(client.gather(futures))


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", help="the sweep file (TOML)")
    ap.add_argument("--out", help="CSV file to write (default: a summary only)")
    ap.add_argument("--scheduler", help="address of a running scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--partitions", type=int, default=16)
    args = ap.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    with open(args.sweep, encoding="utf-8") as f:
        text = f.read()
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
        client = Client(cluster)
    try:
        table = dask_sweep(client, text, args.partitions)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    failed = sum(e is not None for e in table["error"])
    print(f"{len(table['design'])} designs, {failed} failed", file=sys.stderr)
    if args.out:
        cc.write_sweep_csv(table, args.out)
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
