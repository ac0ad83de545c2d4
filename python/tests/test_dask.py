"""The Dask example (examples/python/dask_sweep.py) on a LocalCluster of 2 workers equals the
serial sweep row for row, and its CSV equals the command's."""

from __future__ import annotations

import importlib.util

import pytest

import coated_contact as cc

from conftest import REPO

distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed")

spec = importlib.util.spec_from_file_location("dask_sweep", REPO / "examples" / "python" / "dask_sweep.py")
dask_sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dask_sweep)

# 8 x 3 designs, one invalid region (a Poisson ratio above 0.5)
SWEEP = """
[bodies]
sphere_radius = 0.01
[coating]
thickness = { from = 5e-6, to = 1e-4, steps = 8, spacing = "log" }
youngs_modulus = 450e9
poisson_ratio = { values = [0.2, 0.25, 0.55] }
[substrate]
youngs_modulus = 210e9
poisson_ratio = 0.3
[load]
normal = 50.0
tangential = 5.0
friction = 0.3
"""


def test_partitions_cover_every_design_once():
    parts = dask_sweep.partitions(24, 5)
    assert [d for p in parts for d in p] == list(range(24)) and len(parts) == 5
    assert dask_sweep.partitions(3, 10) == [[0], [1], [2]]


def test_a_local_cluster_of_two_workers_equals_the_serial_sweep(cli, tmp_path):
    serial = cc.sweep(SWEEP, out_dir=tmp_path)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            table = dask_sweep.dask_sweep(client, SWEEP, parts=7, threads_per_task=1)
    assert list(table) == list(serial)
    assert len(table["design"]) == 24
    for i in range(24):
        assert {k: table[k][i] for k in table} == {k: serial[k][i] for k in serial}, i
    for nu, e in zip(table["coating.poisson_ratio"], table["error"]):
        if nu > 0.5:
            assert "coating.poisson_ratio" in e
        else:
            # the thinnest coating (a/H near 200) is beyond the dense micro-slip solver: recorded
            assert e is None or "did not converge" in e
    # the example's CSV is the command's CSV, byte for byte
    (tmp_path / "s.toml").write_text(SWEEP)
    r = cli.run(["sweep", "s.toml", "--out", "cli.csv"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    cc.write_sweep_csv(table, tmp_path / "dask.csv")
    assert (tmp_path / "dask.csv").read_text() == (tmp_path / "cli.csv").read_text()
