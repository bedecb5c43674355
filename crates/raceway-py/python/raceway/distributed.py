"""Raceway studies on a Dask cluster, or on any process pool.

:func:`raceway.sweep` with ``client=`` and :func:`map_cases` split the work into ranges,
ship case documents (TOML text, never pickled Rust objects) to the workers, warm-start within
each range, and gather in order. Any ``dask.distributed.Client`` works: a ``LocalCluster`` on
a laptop, ``dask_jobqueue.SLURMCluster`` on an HPC system, ``dask_kubernetes`` on a cloud
(see the README). ``client`` may also be a ``concurrent.futures.Executor`` (e.g.
``ProcessPoolExecutor``) or a pool with ``starmap`` (``multiprocessing.Pool``, and with the
same interface ``ray.util.multiprocessing.Pool``: tested where Ray is installed, checked with
Ray 2.61.0; the CI environment has no Ray and skips that test). Workers need the
same ``raceway`` package installed; case files that name other files
(``[lubricant] file = ...``) need those files at the same path on the workers.
"""

from __future__ import annotations

import math
from typing import Any, List, Optional, Sequence, Tuple

from . import _native
from ._case import Case, Result
from ._sweep import CHUNK, Axes, Part, _run_range, chunk_ranges

__all__ = ["map_cases", "worker_count"]


def _is_dask(client: Any) -> bool:
    return hasattr(client, "scheduler_info") and hasattr(client, "gather")


def worker_count(client: Any) -> int:
    """Number of worker threads of the cluster behind ``client`` (a Dask client), or worker
    processes of an executor or pool (at least 1)."""
    if not _is_dask(client):
        # concurrent.futures executors and multiprocessing pools keep their size here, Ray's
        # Pool its actors.
        for attribute in ("_max_workers", "_processes"):
            n = getattr(client, attribute, None)
            if isinstance(n, int) and n > 0:
                return n
        actors = getattr(client, "_actor_pool", None)
        if isinstance(actors, (list, tuple)) and actors:
            return len(actors)
        return 1
    try:
        info = client.scheduler_info()
        workers = info.get("workers", {})
        threads = sum(int(w.get("nthreads", 1)) for w in workers.values())
        return max(1, threads)
    except Exception:  # pragma: no cover - any client without scheduler_info
        return 1


def _default_chunk(total: int, client: Any) -> int:
    return max(1, math.ceil(total / (4 * worker_count(client))))


def _run_all(
    client: Any, function: Any, arguments: List[Tuple[Any, ...]], progress: bool
) -> List[Any]:
    """``function(*a)`` for every ``a`` of ``arguments`` on ``client``, in order: a Dask client
    (``submit`` and ``gather``; ``progress`` shows Dask's progress bar), an executor
    (``submit`` and each future's ``result``) or a pool (``starmap``); ``progress`` is ignored
    for the last two."""
    if _is_dask(client):
        futures = [client.submit(function, *a, pure=False) for a in arguments]
        if progress:
            from dask.distributed import progress as show

            show(futures)
        gathered: List[Any] = client.gather(futures)
        return gathered
    if hasattr(client, "submit"):
        return [f.result() for f in [client.submit(function, *a) for a in arguments]]
    if hasattr(client, "starmap"):
        return list(client.starmap(function, arguments))
    raise TypeError(
        "client must be a dask.distributed.Client, a concurrent.futures.Executor or a pool "
        f"with starmap (multiprocessing.Pool), not {type(client).__name__}"
    )


def _submit_ranges(
    client: Any,
    case: Case,
    axes: Axes,
    total: int,
    warm_start: bool,
    chunk_size: Optional[int],
    progress: bool,
    reports: bool,
) -> List[Part]:
    size = chunk_size if chunk_size is not None else _default_chunk(total, client)
    ranges = chunk_ranges(total, size)
    directory = case._native.directory
    args = (
        case.toml,
        case.origin,
        case._native.default_name,
        None if directory is None else str(directory),
        axes,
    )
    work = [(*args, start, end, warm_start, reports) for start, end in ranges]
    return _run_all(client, _run_range, work, progress)


def _solve_texts(
    documents: Sequence[Tuple[str, str, Optional[str], Optional[str]]], warm_start: bool
) -> List[Tuple[str, str]]:
    """Solves cases given as TOML text in order (a Dask task), in chunks of :data:`CHUNK`
    cases, each case warm-started from the previous one of its chunk. The documents start at a
    multiple of CHUNK in the whole list, so the chunks are those of the whole list. Gives each
    report's (compact, pretty) JSON."""
    natives = [_native.NativeCase.from_text(*d) for d in documents]
    out: List[Tuple[str, str]] = []
    for s in range(0, len(natives), CHUNK):
        reports = _native.solve_cases(natives[s : s + CHUNK], warm_start)
        out.extend((r.json(False), r.json(True)) for r in reports)
    return out


def map_cases(
    cases: Sequence[Case],
    client: Any = None,
    *,
    chunk_size: Optional[int] = None,
    warm_start: bool = True,
    progress: bool = False,
) -> List[Result]:
    """Solves every case and gives their :class:`raceway.Result` in the same order
    (unconverged results included, ``converged`` false; nothing raises for a point).

    Cases are solved in chunks of :data:`raceway.CHUNK` consecutive cases, each warm-started
    from the previous converged case of its chunk (retried cold if that fails), so neighbouring
    cases should be neighbouring operating points for the warm start to help
    (``warm_start=False``: every case as its own ``solve()``). The chunks are sent to the
    workers in ranges of ``chunk_size`` cases (rounded up to whole chunks; by default about
    four ranges per worker). ``client=None`` solves the same chunks here: the numbers do not
    depend on the cluster or on ``chunk_size``.
    """
    cases = list(cases)
    for c in cases:
        if not isinstance(c, Case):
            raise TypeError("map_cases takes a sequence of raceway.Case")
    if not cases:
        return []
    if chunk_size is None:
        chunk_size = (
            len(cases) if client is None else _default_chunk(len(cases), client)
        )
    documents = []
    for c in cases:
        d = c._native.directory
        documents.append((c.toml, c.origin, c._native.default_name, None if d is None else str(d)))
    ranges = chunk_ranges(len(cases), int(chunk_size))
    if client is None:
        parts = [_solve_texts(documents[s:e], warm_start) for s, e in ranges]
    else:
        parts = _run_all(
            client, _solve_texts, [(documents[s:e], warm_start) for s, e in ranges], progress
        )
    return [Result(compact, pretty) for part in parts for compact, pretty in part]
