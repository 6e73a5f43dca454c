"""Ctrl-C stops the long calls: a stage's evaluation, Stage 1's training and the experiment
raise KeyboardInterrupt soon after SIGINT, not when they would have finished."""

import signal
import subprocess
import sys
import time

import pytest

# Each script starts a call that takes tens of seconds, and prints "started" first.
SCRIPTS = {
    "Stage1.evaluate": """
import graspling as g
s = g.Stage1(g.Stage1Config(), BACKEND)
targets = s.held_out_targets(400)
print("started", flush=True)
s.evaluate(targets)
""",
    "Stage2.evaluate": """
import graspling as g
s1 = g.Stage1(g.Stage1Config(), BACKEND)
s2 = g.Stage2(s1)
print("started", flush=True)
s2.evaluate(s2.grid() * 3, perturbed=False)
""",
    "Stage1.run": """
import graspling as g
s = g.Stage1(g.Stage1Config(), BACKEND)
print("started", flush=True)
s.run()
""",
}


@pytest.mark.parametrize("call", sorted(SCRIPTS))
def test_ctrl_c_stops_a_long_call(call):
    script = SCRIPTS[call].replace("BACKEND", repr("bullet"))
    p = subprocess.Popen(
        [sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.5)  # well inside the call
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    stopped_after = time.monotonic() - sent
    assert p.returncode != 0
    assert "KeyboardInterrupt" in err, err
    # Evaluations stop at their trials' next step; Stage1.run finishes the trial under way
    # (a few seconds, more on a loaded machine: 5.8 s was seen beside a browser test). Each
    # call would have run for minutes, so 15 s still tells an interrupted call from one that
    # ran to its end.
    assert stopped_after < 15.0, f"{call} took {stopped_after:.1f} s to stop"
