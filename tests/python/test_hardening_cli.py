"""Issue 18, the command line's part: hostile but fair inputs to ``graspling`` end in one line
and exit code 2 (or run correctly), never a traceback, a crash or files written or lost.

Each test here failed before its fix: a crash or a traceback, a run folder touched by a
config refused later, two runs into one folder, a meaningless run reported complete, a seed
whose own config.json was refused, a silent fallback to a default."""

import json
import os
import subprocess
import sys
from pathlib import Path

import graspling._graspling as g
import pytest
from graspling._util import LOCK_FILE, folder_lock
from graspling.cli import main
from test_experiment import experiment, snapshot, tiny, tiny_config, write_config  # noqa: F401 (tiny: a fixture)

RUN_FILES = ("report.json", "trials.csv", "config.json", "checkpoint.bin")


def cli(*argv: str) -> subprocess.CompletedProcess:
    """``python -m graspling ...`` in a child process: a crash there fails the test, not pytest."""
    return subprocess.run(
        [sys.executable, "-m", "graspling", *argv],
        capture_output=True,
        text=True,
        errors="backslashreplace",
        timeout=600,
    )


def one_line_error(err: str) -> bool:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    return len(lines) == 1 and lines[0].startswith("graspling: error:") and "Traceback" not in err


def fake_run(folder: Path) -> dict:
    """A folder holding another run's files (and its figures), as a snapshot to compare."""
    folder.mkdir(parents=True)
    for name in (*RUN_FILES, "fig4a.png", "report.md"):
        (folder / name).write_bytes(b"the earlier run's " + name.encode())
    return snapshot(folder)


# ---- 4: nesting depth and size limits ----


def deep_config(tmp_path: Path, depth: int) -> Path:
    text = '{"stage1": {"network": {"hidden_layers": ' + "[" * depth + "]" * depth + "}}}"
    path = tmp_path / "deep.json"
    path.write_text(text)
    return path


@pytest.mark.parametrize("extra", [[], ["--print-config"]])
def test_a_config_nested_100000_deep_is_refused_naming_the_file_and_the_limit(tmp_path, extra):
    path = deep_config(tmp_path, 100_000)  # 200 KB
    r = cli("experiment", "--config", str(path), "--out", str(tmp_path / "run"), *extra)
    assert r.returncode == 2, r.stderr[-2000:]
    assert one_line_error(r.stderr) and str(path) in r.stderr and "64 levels" in r.stderr
    assert not (tmp_path / "run").exists()


def test_a_config_nested_as_deep_as_the_limit_is_read_to_its_key(tmp_path, capsys):
    # 64 levels pass the depth check (and fail as a wrong value for the key, by name).
    assert main(["experiment", "--config", str(deep_config(tmp_path, 61)), "--print-config"]) == 2
    err = capsys.readouterr().err
    assert "stage1.network.hidden_layers" in err and "levels" not in err


def test_an_endless_config_file_is_refused_after_the_size_limit(tmp_path):
    r = cli("experiment", "--config", "/dev/zero", "--out", str(tmp_path / "run"))
    assert r.returncode == 2 and one_line_error(r.stderr)
    assert "/dev/zero" in r.stderr and str(g.experiment.MAX_CONFIG_BYTES) in r.stderr
    assert not (tmp_path / "run").exists()


def test_a_config_over_the_size_limit_is_refused_and_one_under_it_is_read(tmp_path, capsys):
    text = g.experiment.ExperimentConfig().to_json()
    big = tmp_path / "big.json"
    big.write_text(text + " " * (g.experiment.MAX_CONFIG_BYTES - len(text) + 1))
    assert main(["experiment", "--config", str(big), "--print-config"]) == 2
    assert "larger than" in capsys.readouterr().err
    big.write_text(text + " " * (g.experiment.MAX_CONFIG_BYTES - len(text)))
    assert main(["experiment", "--config", str(big), "--print-config"]) == 0


# ---- 6: every check before the out dir is touched, named by key and file ----

BAD_COMPONENTS = [
    (
        lambda c: c["stage1"]["network"].update(input_min=[0.5, 0, 0], input_max=[0.5, 1, 1]),
        "stage1.network.input_m",
    ),
    (
        lambda c: c["stage2"]["network"].update(
            perturbation_min=[0.3, -0.3, -0.3], perturbation_max=[0.1, 0.3, 0.3]
        ),
        "stage2.network.perturbation_m",
    ),
    (lambda c: c["stage1"]["sampler"].update(min_distance=100), "stage1.sampler.min_distance"),
    (lambda c: c["stage1"]["sampler"].update(motor_ranges=[[0, 0]] * 4), "stage1.sampler."),
]


@pytest.mark.parametrize("edit, key", BAD_COMPONENTS)
def test_a_config_the_components_refuse_writes_nothing_and_names_key_and_file(
    edit, key, tmp_path, capsys
):
    cfg = tiny_config()
    edit(cfg)
    path = write_config(tmp_path, cfg)
    out = tmp_path / "run"
    assert experiment(g.physics.default_backend(), path, out) == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and err.startswith("graspling: error: " + key) and str(path) in err
    assert "Config." not in err  # no C++ struct's name
    assert not out.exists()
    # ... nor with --force over an earlier run: its files stay as they were.
    before = fake_run(out)
    assert experiment(g.physics.default_backend(), path, out, "--force") == 2
    assert key in capsys.readouterr().err
    assert snapshot(out) == before
    # --print-config refuses it too, and so does loading it.
    assert main(["experiment", "--config", str(path), "--print-config"]) == 2
    with pytest.raises(g.ConfigError, match=key.replace(".", r"\.")):
        g.experiment.ExperimentConfig.load(path)


def test_the_runner_checks_the_components_before_the_out_dir(tmp_path):
    # The C++ runner's own check, for a config built in code (no file): the key, and no folder.
    cfg = g.experiment.ExperimentConfig.from_json(json.dumps(tiny_config()))
    cfg.stage1.sampler.min_distance = 100
    opts = g.experiment.RunOptions()
    opts.out_dir = str(tmp_path / "run")
    with pytest.raises(g.ConfigError, match=r"stage1\.sampler\.min_distance"):
        g.experiment.run_experiment(cfg, g.physics.default_backend(), opts)
    assert not (tmp_path / "run").exists()


# ---- 7: a lock on the run folder ----


def test_a_second_run_into_a_locked_folder_is_refused_and_loses_nothing(tiny, tmp_path, capsys):
    out = tmp_path / "run"
    before = fake_run(out)
    with folder_lock(out):  # as a run under way holds it
        assert experiment(g.physics.default_backend(), tiny, out, "--force") == 2
        err = capsys.readouterr().err
        assert one_line_error(err) and "in use by another run" in err
        assert experiment(g.physics.default_backend(), tiny, out, "--resume") == 2
    after = snapshot(out)
    del after[LOCK_FILE]
    assert after == before


def test_the_runner_itself_takes_the_lock(tmp_path):
    # g.experiment.run_experiment (the C++ runner, no CLI around it) takes the folder's lock itself: a
    # folder another run holds is an OutputError, and its files stay as they were.
    out = tmp_path / "run"
    before = fake_run(out)
    cfg = g.experiment.ExperimentConfig.from_json(json.dumps(tiny_config()))
    opts = g.experiment.RunOptions()
    opts.out_dir = str(out)
    opts.force = True
    with folder_lock(out):
        with pytest.raises(g.OutputError, match="in use by another run"):
            g.experiment.run_experiment(cfg, g.physics.default_backend(), opts)
    after = snapshot(out)
    del after[LOCK_FILE]
    assert after == before


def test_a_run_holds_the_lock_in_another_process(tiny, tmp_path):
    # The lock is the kernel's (flock): a process holding it refuses this one.
    out = tmp_path / "run"
    out.mkdir()
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            (
                "import sys, fcntl, os; fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT); "
                "fcntl.flock(fd, fcntl.LOCK_EX); print('locked', flush=True); sys.stdin.read()"
            ),
            str(out / LOCK_FILE),
        ],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "locked"
        r = cli("experiment", "--config", str(tiny), "--out", str(out), "--quiet")
        assert r.returncode == 2 and "in use by another run" in r.stderr
        assert sorted(p.name for p in out.iterdir()) == [LOCK_FILE]
    finally:
        holder.stdin.close()
        holder.wait()


def test_a_second_study_into_a_locked_folder_is_refused(tmp_path, capsys):
    out = tmp_path / "study"
    with folder_lock(out, "study"):
        assert main(["study", "experiment", "--out", str(out), "--set", "stage1.trials=0"]) == 2
    assert "in use by another study" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == [LOCK_FILE]


# ---- 8: a timeout no step count reaches ----


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda c: c["stage1"]["trial"].update(timeout=1e19), "stage1.trial.timeout"),
        (
            lambda c: c["stage1"]["trial"].update(timeout=1e7),
            "stage1.trial.timeout",
        ),  # 1e10 steps of 1 ms
        (lambda c: c["stage1"]["trial"].update(settle_hold=1e19), "stage1.trial.settle_hold"),
        (lambda c: c["stage1"]["trial"].update(touch_window=1e300), "stage1.trial.touch_window"),
        (
            lambda c: c["stage2"]["trial"]["test"].update(hold_time=1e19),
            "stage2.trial.test.hold_time",
        ),
    ],
)
def test_a_duration_no_step_count_reaches_is_refused(edit, key, tmp_path, capsys):
    cfg = tiny_config()
    edit(cfg)
    out = tmp_path / "run"
    assert experiment(g.physics.default_backend(), write_config(tmp_path, cfg), out) == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and key in err and "time steps" in err
    assert not out.exists()


def test_a_long_but_reachable_timeout_is_accepted():
    cfg = tiny_config()
    cfg["stage1"]["trial"]["timeout"] = 1e5  # 1e8 steps
    assert g.experiment.ExperimentConfig.from_json(json.dumps(cfg)).stage1.trial.timeout == 1e5


# ---- 9: seeds, one-line errors, empty names, zoom, --force's figures ----


@pytest.mark.parametrize("seed", [2**63, 2**63 + 12345, 2**64 - 1])
def test_a_seed_at_or_above_2_63_reads_back_from_its_own_config(seed, tmp_path, capsys):
    assert main(["experiment", "--seed", str(seed), "--print-config"]) == 0
    text = capsys.readouterr().out
    own = tmp_path / "config.json"
    own.write_text(text)
    assert g.experiment.ExperimentConfig.load(own).seed == seed
    assert main(["experiment", "--config", str(own), "--print-config"]) == 0
    assert capsys.readouterr().out == text


def test_a_run_with_a_seed_above_2_63_resumes(tiny, tmp_path, capsys):
    out = tmp_path / "run"
    seed = str(2**63 + 7)
    assert (
        experiment(g.physics.default_backend(), tiny, out, "--seed", seed, "--stop-after", "1") == 0
    )
    assert json.loads((out / "config.json").read_text())["seed"] == int(seed)
    capsys.readouterr()
    assert (
        main(
            [
                "experiment",
                "--backend",
                g.physics.default_backend(),
                "--out",
                str(out),
                "--quiet",
                "--resume",
                "--seed",
                seed,
                "--stop-after",
                "2",
            ]
        )
        == 0
    ), capsys.readouterr().err


@pytest.mark.parametrize("seed", ["-1", str(2**64)])
def test_a_seed_outside_0_to_2_64_is_refused(seed, capsys):
    assert main(["experiment", "--seed", seed, "--print-config"]) == 2
    assert one_line_error(capsys.readouterr().err)


def test_study_seeds_outside_0_to_2_64_are_refused(capsys):
    assert main(["study", "experiment", "--seeds", f"{2**64}", "--out", "/nonexistent/x"]) == 2
    assert "2^64" in capsys.readouterr().err


@pytest.mark.parametrize(
    "text, words",
    [
        ('{"stage1": {"trial": {"timeout": 1e309}}}', "not valid JSON"),
        (b'{"stage1": \xff\xfe}', "not valid JSON"),
        (b'{"stage1": {"trials": "\xe9"}}', "not valid JSON"),
    ],
)
def test_an_unparsable_number_or_byte_is_one_line(text, words, tmp_path, capsys):
    path = tmp_path / "bad.json"
    (path.write_bytes if isinstance(text, bytes) else path.write_text)(text)
    assert main(["experiment", "--config", str(path), "--print-config"]) == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and words in err and str(path) in err


def test_a_config_path_that_is_not_utf8_is_one_line(tmp_path):
    name = os.fsdecode(os.fsencode(str(tmp_path)) + b"/conf\xff.json")
    Path(name).write_text("{}")
    r = cli("experiment", "--config", name, "--print-config")
    assert r.returncode == 0, r.stderr
    Path(name).write_text('{"seed": -1}')
    r = cli("experiment", "--config", name, "--print-config")
    assert r.returncode == 2 and one_line_error(r.stderr) and "seed" in r.stderr
    r = cli("experiment", "--config", name + "-missing", "--print-config")
    assert r.returncode == 2 and one_line_error(r.stderr)


def test_a_config_that_is_a_folder_is_one_line(tmp_path, capsys):
    assert main(["experiment", "--config", str(tmp_path), "--print-config"]) == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and "folder" in err


def test_a_folder_where_the_checkpoint_should_be_is_one_line(tiny, tmp_path, capsys):
    out = tmp_path / "run"
    (out / "checkpoint.bin").mkdir(parents=True)
    (out / "checkpoint.bin" / "x").write_text("x")
    assert experiment(g.physics.default_backend(), tiny, out, "--resume") == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and "checkpoint.bin" in err and "folder" in err
    assert experiment(g.physics.default_backend(), tiny, out, "--force") == 2
    assert one_line_error(capsys.readouterr().err)
    assert (out / "checkpoint.bin" / "x").read_text() == "x"


@pytest.mark.parametrize(
    "argv",
    [
        ["experiment", "--backend", "", "--print-config"],
        ["experiment", "--out", "", "--print-config"],
        ["experiment", "--config", "", "--print-config"],
        ["reach", "--backend", ""],
        ["retina", "--backend", ""],
        ["retina", "--zoom", "-3"],
        ["retina", "--zoom", "0"],
        ["retina", "--png", ""],
        ["stage1", "--backend", ""],
        ["touch-demo", "--out", ""],
        ["tune-pid", "--out", ""],
        ["study", "experiment", "--out", ""],
    ],
)
def test_an_empty_name_or_a_senseless_zoom_is_refused_not_defaulted(
    argv, tmp_path, capsys, monkeypatch
):
    monkeypatch.chdir(tmp_path)  # so that nothing a fallback wrote could land in the repository
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and ("must name" in err or "must be in [1, 64]" in err)
    assert list(tmp_path.iterdir()) == []


def test_retina_zoom_1_writes_the_image_at_its_own_size(tmp_path, capsys):
    png = tmp_path / "r.png"
    assert main(["retina", "--png", str(png), "--zoom", "1"]) == 0
    w, h = g.vision.RetinaSpec().width, g.vision.RetinaSpec().height
    assert png.read_bytes()[16:24] == w.to_bytes(4, "big") + h.to_bytes(4, "big")


def test_force_removes_the_replaced_runs_figures(tiny, tmp_path, capsys):
    out = tmp_path / "run"
    fake_run(out)
    assert experiment(g.physics.default_backend(), tiny, out, "--force", "--stop-after", "1") == 0
    # The partial run draws no Fig. 4a: the earlier run's is gone, not left beside it.
    assert not (out / "fig4a.png").exists()
    assert b"earlier" not in (out / "report.md").read_bytes()
    assert json.loads((out / "report.json").read_text())["status"] == "partial"


def test_a_set_value_nested_too_deep_for_python_is_one_line(capsys):
    assert (
        main(
            [
                "study",
                "experiment",
                "--set",
                "stage1.trials=" + "[" * 50_000 + "]" * 50_000,
                "--out",
                "/nonexistent/x",
            ]
        )
        == 2
    )
    assert one_line_error(capsys.readouterr().err)
