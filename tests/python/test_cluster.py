"""Where a study's runs execute (graspling.cluster): failures reported by name with the rest
saved, a task's folders shipped to a worker that does not see the study's folder and back,
and a tiny study on a local two-node Ray cluster giving the same results as run locally, with
a worker that dies retried."""

import json
import os
import secrets
import shutil
import subprocess
import sys
import time
from pathlib import Path

import graspling._graspling as g
import pytest
from graspling import cluster, study
from graspling.cli import main
from test_experiment import tiny_config, without_timing, write_config

# ---- module-level job functions (picklable for worker processes and Ray) ----


def _echo(job: dict) -> dict:
    if job.get("fail"):
        raise ValueError(f"job {job['file']} was told to fail")
    return {"value": job["value"] * 2, "wall_s": 0.0}


def _touch_run_dir(job: dict) -> dict:
    """Reads what the folder holds, adds a file and returns the folder's path."""
    run = Path(job["run_dir"])
    run.mkdir(parents=True, exist_ok=True)
    seen = sorted(p.name for p in run.iterdir())
    (run / "sub").mkdir(exist_ok=True)
    (run / "sub" / "new.txt").write_text(f"written in {run}")
    return {"run_dir": str(run), "seen": seen, "wall_s": 0.0}


def _die_once(job: dict) -> dict:
    """Kills its own worker the first time (a marker file remembers), then succeeds."""
    marker = Path(job["marker"])
    if not marker.exists():
        marker.write_text("died")
        os._exit(3)
    return {"value": job["value"], "wall_s": 0.0}


def _jobs(n: int, **extra) -> list[dict]:
    return [
        {"file": f"job{i}.json", "key": f"k{i}", "overrides": [], "value": i, **extra}
        for i in range(n)
    ]


# ---- local processes ----


def test_a_failed_job_is_reported_by_name_after_the_others_are_saved(tmp_path):
    jobs = _jobs(3)
    jobs[1]["fail"] = True
    with pytest.raises(study.StudyRunError) as e:
        study._run_jobs(jobs, tmp_path, _echo, 2)
    assert (
        "1 of 3 runs failed" in str(e.value)
        and "job1.json" in str(e.value)
        and "told to fail" in str(e.value)
    )
    assert sorted(p.name for p in tmp_path.glob("job*.json")) == ["job0.json", "job2.json"]
    # The same study again runs only the failed job.
    jobs[1]["fail"] = False
    results = study._run_jobs(jobs, tmp_path, _echo, 2)
    assert [r["value"] for r in results] == [0, 2, 4]


def test_a_failed_run_exits_1_naming_it(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(
        cluster, "_local", lambda jobs, fn, processes: iter([(0, RuntimeError("no engine"))])
    )
    rc = main(
        [
            "study",
            "experiment",
            "--backends",
            g.physics.available_backends()[0],
            "--out",
            str(tmp_path / "s"),
        ]
    )
    assert rc == 1
    err = capsys.readouterr().err
    assert "1 of 1 runs failed" in err and "experiment-" in err and "no engine" in err


def test_ray_options_are_checked_before_anything_runs(tmp_path, capsys):
    out = tmp_path / "s"
    assert main(["study", "experiment", "--ray", "--ray-cpus", "0", "--out", str(out)]) == 2
    assert "--ray-cpus" in capsys.readouterr().err
    assert main(["study", "ceiling", "--ray", "--ray-retries", "-1", "--out", str(out)]) == 2
    assert "--ray-retries" in capsys.readouterr().err
    assert not out.exists()


# ---- a task's folders, shipped (no Ray needed) ----


def test_a_task_that_does_not_see_the_study_folder_works_on_a_copy_whose_files_come_back(tmp_path):
    run = tmp_path / "study" / "runs" / "r1"
    run.mkdir(parents=True)
    (run / "checkpoint.bin").write_bytes(b"\x00\x01resume me")
    job = {"run_dir": str(run), "file": "r1.json"}
    token_path = tmp_path / "study" / cluster.TOKEN_FILE
    token_path.write_text("the driver's token")
    packed = cluster.pack_folders(job)
    assert packed == {"run_dir": {"checkpoint.bin": b"\x00\x01resume me"}}
    reply = cluster.run_task(_touch_run_dir, job, str(token_path), "another machine's view", packed)
    assert reply["files"] is not None  # shipped: the worker did not see the token
    assert reply["result"]["seen"] == ["checkpoint.bin"]  # it resumed from the shipped folder
    assert not (run / "sub").exists()  # nothing written here by the worker
    result = cluster.unpack_reply(job, reply)
    assert result["run_dir"] == str(run)  # the path the job named, not the worker's
    assert (run / "sub" / "new.txt").read_text().startswith("written in ")
    assert (run / "checkpoint.bin").read_bytes() == b"\x00\x01resume me"


def test_a_task_that_sees_the_study_folder_works_in_place(tmp_path):
    run = tmp_path / "runs" / "r1"
    job = {"run_dir": str(run), "file": "r1.json"}
    token_path = tmp_path / cluster.TOKEN_FILE
    token_path.write_text("t")
    reply = cluster.run_task(_touch_run_dir, job, str(token_path), "t", cluster.pack_folders(job))
    assert reply["files"] is None
    assert (run / "sub" / "new.txt").read_text() == f"written in {run}"
    assert cluster.unpack_reply(job, reply)["run_dir"] == str(run)
    # No token (--ray-ship-folders): shipped although the folder is in sight.
    reply = cluster.run_task(_touch_run_dir, job, str(token_path), None, cluster.pack_folders(job))
    assert reply["files"] is not None and reply["result"]["run_dir"] != str(run)
    assert reply["result"]["seen"] == ["sub"]  # the copy holds what the folder held
    assert cluster.unpack_reply(job, reply)["run_dir"] == str(run)


def test_a_shipped_file_may_not_leave_its_folder(tmp_path):
    with pytest.raises(ValueError, match="leaves its folder"):
        cluster._write_files(tmp_path, {"../escape.txt": b"x"})
    assert not (tmp_path.parent / "escape.txt").exists()


# ---- a local two-node Ray cluster ----

PORT = 6391  # not Ray's default 6379, so a cluster of the user's is left alone
# Ray >= 2.61 runs every cluster with token authentication (2.59-2.60 local ones): every node
# and every client needs the same token. One per test session, given to each process below;
# older Rays ignore both variables.
RAY_ENV = {**os.environ, "RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN": secrets.token_hex(32)}


def _ray_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    exe = shutil.which("ray") or str(Path(sys.executable).with_name("ray"))
    return subprocess.run(
        [exe, *args], capture_output=True, text=True, timeout=180, check=check, env=RAY_ENV
    )


@pytest.fixture(scope="module")
def two_nodes():
    """A Ray head and one worker node on this machine, one CPU each; stopped afterwards."""
    common = ["--num-cpus=1", "--node-ip-address=127.0.0.1", "--disable-usage-stats"]
    head = _ray_cli(
        "start", "--head", f"--port={PORT}", "--include-dashboard=false", *common, check=False
    )
    assert head.returncode == 0, (
        f"ray start --head --port={PORT} failed (a Ray left running? `ray stop` ends it): "
        + head.stderr[-1500:]
    )
    try:
        _ray_cli("start", f"--address=127.0.0.1:{PORT}", *common)
        address = f"127.0.0.1:{PORT}"
        deadline = time.time() + 60
        while True:
            probe = subprocess.run(
                [
                    sys.executable,
                    "-c",
                    f"import ray; ray.init(address={address!r}, log_to_driver=False); "
                    "print(sum(1 for n in ray.nodes() if n['Alive']))",
                ],
                capture_output=True,
                text=True,
                timeout=120,
                env=RAY_ENV,
            )
            if probe.stdout.strip().endswith("2") or time.time() > deadline:
                break
            time.sleep(1)
        assert probe.stdout.strip().endswith("2"), (
            f"the cluster has not two nodes: {probe.stdout} {probe.stderr[-500:]}"
        )
        yield address
    finally:
        _ray_cli("stop", "--force", check=False)


def _graspling(*args: str) -> subprocess.CompletedProcess:
    """The CLI in a process of its own: Ray never starts in the test process (later tests fork
    worker pools, which a process holding Ray's threads must not)."""
    return subprocess.run(
        [sys.executable, "-m", "graspling", *args],
        capture_output=True,
        text=True,
        timeout=900,
        env=RAY_ENV,
    )


def test_a_tiny_study_on_two_ray_nodes_gives_the_local_results(two_nodes, tmp_path):
    config = write_config(tmp_path, tiny_config())
    backends = ",".join(g.physics.available_backends())
    base = [
        "study",
        "experiment",
        "--backends",
        backends,
        "--seeds",
        "1",
        "--config",
        str(config),
        "--json",
    ]
    p = _graspling(*base, "--out", str(tmp_path / "local"), "--processes", "2")
    assert p.returncode == 0, p.stderr[-2000:]
    local = json.loads(p.stdout)
    p = _graspling(*base, "--out", str(tmp_path / "ray"), "--ray", two_nodes)
    assert p.returncode == 0, p.stderr[-2000:]
    remote = json.loads(p.stdout)
    assert [(r["backend"], r["seed"]) for r in remote] == [(r["backend"], r["seed"]) for r in local]
    for a, b in zip(local, remote):
        assert {k: v for k, v in a["headline"].items() if k != "wall_s"} == {
            k: v for k, v in b["headline"].items() if k != "wall_s"
        }
        # Each run's folder is where a local run puts it, relative to the study's folder as given.
        assert Path(b["run_dir"]).parent == tmp_path / "ray" / "runs"
        ra = json.loads((Path(a["run_dir"]) / "report.json").read_text())
        rb = json.loads((Path(b["run_dir"]) / "report.json").read_text())
        assert without_timing(ra) == without_timing(rb)
    assert not (tmp_path / "ray" / cluster.TOKEN_FILE).exists()
    assert "shipped:" not in p.stderr  # one machine: every worker sees the study's folder
    # Rerun: everything comes from the study's cache, without starting a task.
    p = _graspling(*base, "--out", str(tmp_path / "ray"), "--ray", two_nodes)
    assert p.returncode == 0 and "cached" in p.stderr
    # Shipped: every task takes its run folder to a temporary one and sends it back through
    # Ray, as for a worker that does not see the study's folder; the folders come out the same.
    p = _graspling(
        *base, "--out", str(tmp_path / "shipped"), "--ray", two_nodes, "--ray-ship-folders"
    )
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stderr.count("shipped:") == len(local), p.stderr[-2000:]
    shipped = json.loads(p.stdout)
    for a, b in zip(local, shipped):
        assert {k: v for k, v in a["headline"].items() if k != "wall_s"} == {
            k: v for k, v in b["headline"].items() if k != "wall_s"
        }
        assert Path(b["run_dir"]).parent == tmp_path / "shipped" / "runs"  # not the worker's folder
        assert sorted(p.name for p in Path(a["run_dir"]).iterdir()) == sorted(
            p.name for p in Path(b["run_dir"]).iterdir()
        )
        ra = json.loads((Path(a["run_dir"]) / "report.json").read_text())
        rb = json.loads((Path(b["run_dir"]) / "report.json").read_text())
        assert without_timing(ra) == without_timing(rb)


# Runs in a process of its own (see _graspling): jobs whose worker dies once, on the cluster.
RETRY_SCRIPT = """
import json, sys
from pathlib import Path
import ray
sys.path.insert(0, {tests!r})
import test_cluster as t
ray.cloudpickle.register_pickle_by_value(t)  # the workers cannot import the test module
from graspling import cluster, study
out, address = Path({out!r}), {address!r}
report = {{}}
retry = cluster.RayOptions(address=address, cpus_per_task=1, retries=1, local_cpus=1)
jobs = t._jobs(2)
for j in jobs:
    j["marker"] = str(out / f"marker-{{j['value']}}")
report["retried"] = [r["value"] for r in study._run_jobs(jobs, out / "retried", t._die_once, 1, retry)]
none = cluster.RayOptions(address=address, cpus_per_task=1, retries=0, local_cpus=1)
jobs = t._jobs(2, marker=str(out / "marker-x"))
jobs[1]["marker"] = str(out / "marker-0")  # exists by now: this one succeeds
try:
    study._run_jobs(jobs, out / "reported", t._die_once, 1, none)
except study.StudyRunError as e:
    report["reported"] = str(e)
try:
    study._run_jobs(t._jobs(1, fail=True), out / "raised", t._echo, 1, retry)
except study.StudyRunError as e:
    report["raised"] = str(e)
print(json.dumps(report))
"""


def test_a_ray_task_whose_worker_dies_is_retried_or_reported(two_nodes, tmp_path):
    script = RETRY_SCRIPT.format(
        tests=str(Path(__file__).parent), out=str(tmp_path), address=two_nodes
    )
    p = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=600, env=RAY_ENV
    )
    assert p.returncode == 0, p.stderr[-3000:]
    report = json.loads(p.stdout.strip().splitlines()[-1])
    # Retried: each job's worker died once (its marker says so), and the study finished.
    assert report["retried"] == [0, 1]
    assert all((tmp_path / f"marker-{i}").read_text() == "died" for i in range(2))
    # No retries: the death is reported by name, and the other job is saved.
    assert "1 of 2 runs failed" in report["reported"] and "job0.json" in report["reported"]
    assert (tmp_path / "reported" / "job1.json").exists()
    # A job that raises is reported, not retried.
    assert "told to fail" in report["raised"]
