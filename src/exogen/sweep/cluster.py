"""A dask.distributed cluster for a sweep: connect fast or fail in one line, check the workers' exogen."""
from .._version import __version__
from ..errors import UsageError

#: seconds to wait for the scheduler before giving up
CONNECT_TIMEOUT = 10.0


def _probe():
    """On a worker: its exogen version, or why exogen does not import there."""
    try:
        import exogen
    except Exception as e:                       # noqa: BLE001  (whatever breaks the import, say it)
        return f"cannot import exogen ({type(e).__name__}: {e})"
    return f"exogen {exogen.__version__}"


# Sent by value: a worker without exogen could not unpickle a function of an exogen module.
_probe.__module__ = "__exogen_worker_probe__"


def connect(address, timeout=CONNECT_TIMEOUT):
    """A Client on `address` whose every worker runs this exogen; UsageError in one line otherwise."""
    try:
        from distributed import Client
    except ImportError:
        raise UsageError("--dask needs dask.distributed: pip install 'exogen[dask]'") from None
    try:
        client = Client(address, timeout=timeout)
    except Exception as e:                       # noqa: BLE001  (bad address, refused, timed out)
        raise UsageError(f"--dask {address}: cannot reach a scheduler within {timeout:g} s "
                         f"({type(e).__name__}: {e})") from None
    try:
        check_workers(client, timeout)
    except BaseException:
        client.close()
        raise
    return client


def check_workers(client, timeout=CONNECT_TIMEOUT):
    """UsageError unless the cluster has workers and each runs this exogen version."""
    want = f"exogen {__version__}"
    try:
        client.wait_for_workers(1, timeout=timeout)
        found = client.run(_probe, on_error="return")
    except Exception as e:                       # noqa: BLE001
        raise UsageError(f"--dask: no usable workers within {timeout:g} s ({type(e).__name__}: {e})") from None
    for worker, got in sorted(found.items()):
        if isinstance(got, BaseException) or got != want:
            raise UsageError(f"--dask: worker {worker} has {got if isinstance(got, str) else repr(got)}; "
                             f"every worker needs {want}")


def cores(client):
    """Worker threads of the cluster (at least 1)."""
    workers = client.scheduler_info().get("workers", {})
    return max(1, sum(w.get("nthreads", 1) for w in workers.values()))


def chunk_size(n, cores, lanes):
    """Chunks for a cluster: about four per worker thread, whole groups of SIMD lanes, at most 4096."""
    size = -(-n // (4 * cores))
    return max(lanes, min(4096, -(-size // lanes) * lanes))
