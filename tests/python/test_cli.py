import json
import subprocess
import sys

from graspling.cli import main


def test_backends_command(capsys):
    assert main(["backends", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"bullet", "ode"}


def test_reach_command_json(backend, capsys):
    assert (
        main(["reach", "--backend", backend, "--goal", "0.3", "0.5", "1.2", "0.2", "0.6", "--json"])
        == 0
    )
    r = json.loads(capsys.readouterr().out)
    assert r["backend"] == backend
    assert r["settled"] and r["max_joint_error_rad"] < 0.01
    assert len(r["hand_position_m"]) == 3 and r["settle_time_s"] > 0


def test_reach_command_text(capsys):
    assert main(["reach"]) == 0
    out = capsys.readouterr().out
    assert "settled: yes" in out and "hand position" in out


def test_reach_command_rejects_unknown_backend(capsys):
    assert main(["reach", "--backend", "havok"]) == 2
    assert "havok" in capsys.readouterr().err


def test_reach_command_rejects_goal_out_of_range(capsys):
    assert main(["reach", "--goal", "0", "0", "9", "0", "0"]) == 2
    assert "elbow" in capsys.readouterr().err


def test_console_script_is_installed():
    r = subprocess.run(
        [sys.executable, "-m", "graspling", "backends"], capture_output=True, text=True
    )
    assert r.returncode == 0 and "bullet" in r.stdout
