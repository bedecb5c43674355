"""Studies on process pools other than Dask: a ``concurrent.futures`` executor and a
``multiprocessing`` pool, and Ray's pool of the same interface (where Ray is installed) give
the serial numbers, split the same way as on a Dask cluster."""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import raceway
import raceway.distributed

pd = pytest.importorskip("pandas")

# Spawned, not forked: the parent holds the engine's worker threads.
SPAWN = multiprocessing.get_context("spawn")


def grid():
    # 10 speeds × 20 radial loads = 200 quasi-static points
    return {
        "operating.inner_speed_rpm": np.linspace(1000.0, 20000.0, 10),
        "loads.radial_y_n": np.linspace(0.0, 2000.0, 20),
    }


def assert_same(a, b):
    pd.testing.assert_frame_equal(
        a.drop(columns="solve_seconds"), b.drop(columns="solve_seconds"), check_exact=True
    )


def test_an_executor_and_a_pool_give_the_serial_study(qs_case):
    serial = raceway.sweep(qs_case, grid(), parallel=False)
    assert len(serial) == 200 and serial["point_converged"].all()
    with ProcessPoolExecutor(max_workers=2, mp_context=SPAWN) as executor:
        assert raceway.distributed.worker_count(executor) == 2
        assert_same(serial, raceway.sweep(qs_case, grid(), client=executor))
        assert_same(serial, raceway.sweep(qs_case, grid(), client=executor, chunk_size=30))
    with SPAWN.Pool(2) as pool:
        assert raceway.distributed.worker_count(pool) == 2
        assert_same(serial, raceway.sweep(qs_case, grid(), client=pool))


def test_map_cases_on_an_executor(qs_case):
    cases = [qs_case.with_values({"operating.inner_speed_rpm": 1000.0 * k}) for k in range(1, 13)]
    cases.append(qs_case.with_values({"loads.axial_n": 1e6}))  # not carried
    local = raceway.distributed.map_cases(cases)
    with ProcessPoolExecutor(max_workers=2, mp_context=SPAWN) as executor:
        spread = raceway.distributed.map_cases(cases, executor, chunk_size=5)
    assert [r.to_dict() for r in spread] == [r.to_dict() for r in local]
    assert [r.converged for r in spread] == [True] * 12 + [False]


def test_a_ray_pool_gives_the_serial_study(qs_case):
    """``ray.util.multiprocessing.Pool`` (run where Ray is installed; the test machine's
    environment has no Ray, so there it is skipped; checked with Ray 2.61.0)."""
    ray = pytest.importorskip("ray")
    from ray.util.multiprocessing import Pool

    serial = raceway.sweep(qs_case, grid(), parallel=False)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        pool = Pool(2)
        assert raceway.distributed.worker_count(pool) == 2
        assert_same(serial, raceway.sweep(qs_case, grid(), client=pool))
        cases = [qs_case.with_values({"operating.inner_speed_rpm": 1000.0 * k}) for k in range(1, 7)]
        local = raceway.distributed.map_cases(cases)
        spread = raceway.distributed.map_cases(cases, pool, chunk_size=4)
        assert [r.to_dict() for r in spread] == [r.to_dict() for r in local]
        pool.close()
    finally:
        ray.shutdown()


def test_a_client_without_the_interface_is_refused(qs_case):
    with pytest.raises(TypeError, match="client must be"):
        raceway.sweep(qs_case, grid(), client=object())
