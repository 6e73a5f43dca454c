"""Where a study's runs execute: worker processes on this machine, or Ray tasks (``--ray``).

A study is a list of independent jobs (one per backend × seed × setting). ``execute`` runs
them and yields each job's result, or the exception that ended it, as it finishes; the study
(``study._run_jobs``) writes each result to its folder at once, so a study that is stopped
keeps everything that finished, and a failed job is reported by name and run again by the
next invocation of the same command, never dropped.

``--ray`` runs each job as a Ray task (``pip install 'graspling[cluster]'``):

* ``--ray`` alone starts a local Ray instance with ``--processes`` CPUs (2 by default) and
  stops it at the end; ``--ray ADDRESS`` (``auto``, ``HOST:PORT``) joins a running cluster,
  whose CPUs then decide how many jobs run at once. Every task asks for ``--ray-cpus`` CPUs
  (1 by default).
* A task that dies with its worker or node is run again up to ``--ray-retries`` times (Ray's
  own task retry); a task whose run raises is not retried (the error is the result) and is
  reported like a local failure.
* Files. A job writes to its folders (an experiment's run folder, a ceiling search's Stage 1
  cache). A task first checks that it sees the study's folder (the driver writes a random
  token there): on one machine or a shared filesystem it then works in place, exactly as a
  local run, and an interrupted run resumes from its checkpoint. A worker that does not see
  the folder (or any worker, with ``--ray-ship-folders``) gets the folders' current files
  with the task, works in a temporary folder and sends every file back when it ends, which
  the driver writes into the study's folder; a task interrupted there starts again from the
  files it was sent. Either way the study's folder ends up as a local run leaves it, and the
  results are the same: each run is deterministic given its seed, wherever it runs.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import importlib.util
import secrets
import shutil
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from ._util import atomic_write

# Job keys that name a folder the job writes (experiment run folders, Stage 1 caches).
FOLDER_KEYS = ("run_dir", "cache_dir")
# The token a task reads to tell whether it sees the study's folder.
TOKEN_FILE = ".study-token"
INSTALL_HINT = "pip install 'graspling[cluster]'"


class ClusterError(RuntimeError):
    """Ray is missing or the cluster cannot be reached."""


@dataclass(frozen=True)
class RayOptions:
    address: str | None  # None: start a local instance
    cpus_per_task: float
    retries: int
    local_cpus: int  # the local instance's CPUs (only when address is None)
    ship_folders: bool = False  # send the folders with every task, even to workers that see them


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``--ray`` options every study kind takes."""
    p.add_argument(
        "--ray",
        nargs="?",
        const="",
        default=None,
        metavar="ADDRESS",
        help="run each job as a Ray task: a local Ray instance with the CPUs the study would use locally when no "
        f"ADDRESS is given, else the cluster at ADDRESS (auto, HOST:PORT); needs {INSTALL_HINT}",
    )
    p.add_argument(
        "--ray-cpus",
        type=float,
        default=1.0,
        metavar="N",
        help="with --ray: CPUs each task asks for (default: %(default)s)",
    )
    p.add_argument(
        "--ray-retries",
        type=int,
        default=2,
        metavar="N",
        help="with --ray: times a task whose worker or node died is run again (default: %(default)s)",
    )
    p.add_argument(
        "--ray-ship-folders",
        action="store_true",
        help="with --ray: send each job's folders with its task and back even to a worker that sees the "
        "study's folder (a filesystem the workers share but should not write to)",
    )


def options(args: argparse.Namespace, processes: int) -> RayOptions | None:
    """The Ray options of a parsed command line, or None to run in local processes; checked
    before anything runs (ValueError for a bad value, ClusterError when Ray is missing)."""
    address = getattr(args, "ray", None)
    if address is None:
        return None
    if importlib.util.find_spec("ray") is None:
        raise ClusterError(f"--ray needs Ray, which is not installed: {INSTALL_HINT}")
    if not args.ray_cpus > 0:
        raise ValueError(f"--ray-cpus: must be > 0, got {args.ray_cpus}")
    if args.ray_retries < 0:
        raise ValueError(f"--ray-retries: must be >= 0, got {args.ray_retries}")
    return RayOptions(
        address=address or None,
        cpus_per_task=args.ray_cpus,
        retries=args.ray_retries,
        local_cpus=max(1, processes),
        ship_folders=bool(getattr(args, "ray_ship_folders", False)),
    )


def execute(
    jobs: list[dict[str, Any]],
    fn: Callable[[dict[str, Any]], dict[str, Any]],
    processes: int,
    out: Path,
    ray: RayOptions | None = None,
) -> Iterator[tuple[int, dict[str, Any] | BaseException]]:
    """Runs every job and yields (its index in ``jobs``, its result or the exception that ended
    it), in the order they finish."""
    if not jobs:
        return
    if ray is None:
        yield from _local(jobs, fn, processes)
    else:
        yield from _ray(jobs, fn, out, ray)


def _local(
    jobs: list[dict[str, Any]], fn: Callable[[dict[str, Any]], dict[str, Any]], processes: int
) -> Iterator[tuple[int, dict[str, Any] | BaseException]]:
    with cf.ProcessPoolExecutor(max_workers=max(1, min(processes, len(jobs)))) as pool:
        futures = {pool.submit(fn, job): i for i, job in enumerate(jobs)}
        for fut in cf.as_completed(futures):
            try:
                yield futures[fut], fut.result()
            except Exception as e:  # the run raised, or its worker died (BrokenProcessPool)
                yield futures[fut], e


# ---- Ray ----


def _ray(
    jobs: list[dict[str, Any]],
    fn: Callable[[dict[str, Any]], dict[str, Any]],
    out: Path,
    opts: RayOptions,
) -> Iterator[tuple[int, dict[str, Any] | BaseException]]:
    try:
        import ray
    except ImportError:
        raise ClusterError(f"--ray needs Ray, which is not installed: {INSTALL_HINT}") from None
    out = Path(out).resolve()
    token = secrets.token_hex(16)
    token_path = out / TOKEN_FILE
    out.mkdir(parents=True, exist_ok=True)
    token_path.write_text(token)
    started = not ray.is_initialized()
    if started:
        try:
            if opts.address is None:
                ray.init(num_cpus=opts.local_cpus, include_dashboard=False, log_to_driver=False)
            else:
                ray.init(address=opts.address, log_to_driver=False)
        except (
            Exception
        ) as e:  # ConnectionError, ValueError, RuntimeError, depending on the version
            raise ClusterError(
                f"--ray {opts.address or ''}: cannot start or reach Ray: {e}".replace("  ", " ")
            ) from None
    task = ray.remote(
        num_cpus=opts.cpus_per_task, max_retries=opts.retries, retry_exceptions=False
    )(run_task)
    refs = {}
    pending: list[ray.ObjectRef[dict[str, Any]]] = []
    try:
        for i, job in enumerate(jobs):
            absolute = absolute_folders(job)
            ref = task.remote(
                fn,
                absolute,
                str(token_path),
                None if opts.ship_folders else token,
                pack_folders(absolute),
            )
            refs[ref] = i
            pending.append(ref)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                i = refs[ref]
                try:
                    reply = ray.get(ref)
                except (
                    Exception
                ) as e:  # RayTaskError (the run raised), WorkerCrashedError after the retries, ...
                    yield i, RuntimeError(_short(e))
                    continue
                if reply["files"] is not None:
                    files = [b for f in reply["files"].values() for b in f.values()]
                    print(
                        f"  shipped: {jobs[i].get('file', i)}: {len(files)} files, "
                        f"{sum(map(len, files)) / 1e6:.1f} MB back",
                        file=sys.stderr,
                    )
                yield i, unpack_reply(jobs[i], reply)
    finally:
        for ref in pending:  # only tasks still running (an interrupt): a finished one is left alone
            try:
                ray.cancel(ref, force=True)
            except Exception:
                pass
        if started:
            ray.shutdown()
        token_path.unlink(missing_ok=True)


def _short(e: BaseException) -> str:
    text = str(e).strip()
    return text if len(text) <= 2000 else "..." + text[-2000:]


def absolute_folders(job: dict[str, Any]) -> dict[str, Any]:
    """The job with its folders as absolute paths (a Ray worker's working folder is its own)."""
    return {k: (str(Path(v).resolve()) if k in FOLDER_KEYS and v else v) for k, v in job.items()}


def pack_folders(job: dict[str, Any]) -> dict[str, dict[str, bytes]]:
    """Every file under each of the job's folders, by folder key and relative path."""
    packed: dict[str, dict[str, bytes]] = {}
    for key in FOLDER_KEYS:
        if job.get(key):
            root = Path(job[key])
            packed[key] = (
                {
                    str(p.relative_to(root)): p.read_bytes()
                    for p in sorted(root.rglob("*"))
                    if p.is_file()
                }
                if root.is_dir()
                else {}
            )
    return packed


def _write_files(root: Path, files: dict[str, bytes]) -> None:
    for rel, data in files.items():
        path = root / rel
        if Path(rel).is_absolute() or ".." in Path(rel).parts:
            raise ValueError(f"a shipped file's path leaves its folder: {rel!r}")
        atomic_write(path, data)


def run_task(
    fn: Callable[[dict[str, Any]], dict[str, Any]],
    job: dict[str, Any],
    token_path: str,
    token: str | None,
    packed: dict[str, dict[str, bytes]],
) -> dict[str, Any]:
    """The body of one Ray task (a plain function, so it is tested without Ray): the job in
    place when this worker sees the study's folder, else (or when ``token`` is None) in a
    temporary copy of its folders, whose files go back with the result. The reply names the
    folders the run used."""
    try:
        shared = token is not None and Path(token_path).read_text() == token
    except OSError:
        shared = False
    if shared:
        used = {k: job[k] for k in FOLDER_KEYS if job.get(k)}
        return {"result": fn(job), "files": None, "folders": used}
    work = Path(tempfile.mkdtemp(prefix="graspling-task-"))
    try:
        local = dict(job)
        for key, files in packed.items():
            local[key] = str(work / key)
            Path(local[key]).mkdir(parents=True, exist_ok=True)
            _write_files(Path(local[key]), files)
        result = fn(local)
        return {
            "result": result,
            "files": pack_folders(local),
            "folders": {k: local[k] for k in packed},
        }
    finally:
        shutil.rmtree(work, ignore_errors=True)


def unpack_reply(job: dict[str, Any], reply: dict[str, Any]) -> dict[str, Any]:
    """On the driver: writes a shipped task's files into the job's folders, and gives its
    result the folder paths the job named, not the ones the worker used (absolute in place,
    temporary when shipped)."""
    if reply["files"] is not None:
        for key, files in reply["files"].items():
            _write_files(Path(job[key]), files)
    as_named = {used: job[key] for key, used in reply["folders"].items()}
    return {k: as_named.get(v, v) if isinstance(v, str) else v for k, v in reply["result"].items()}
