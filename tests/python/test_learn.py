import graspling as g
import numpy as np
import pytest


def test_population_code_picks_one_of_two_bumps():
    pc = g.learn.PopulationCode(g.learn.PopulationCodeConfig())
    a = pc.encode_many([-0.3, 0.3])
    d = pc.decode(a)
    assert d.value == pytest.approx(-0.3, abs=1e-9) or d.value == pytest.approx(0.3, abs=1e-9)
    assert pc.decode(pc.encode(0.123)).value == pytest.approx(0.123, abs=1e-9)


def test_reach_network_learns_from_the_buffer_and_saves_exactly(tmp_path):
    rng = g.learn.Rng(7)
    net = g.learn.ReachNetwork(g.learn.ReachNetworkConfig(), rng)
    buf = g.learn.TrainingBuffer()
    target = np.array([0.3, 0.5, 1.2])
    for _ in range(20):
        buf.log(np.array([0.1, -0.2, 0.4]), target, 1.0)
    before = np.linalg.norm(net.goal([0.1, -0.2, 0.4]) - target)
    cfg = g.learn.TrainConfig()
    cfg.epochs = 20
    net.train(buf, cfg, rng)
    after = np.linalg.norm(net.goal([0.1, -0.2, 0.4]) - target)
    assert after < 0.2 * before
    path = tmp_path / "reach.bin"
    net.save(str(path))
    other = g.learn.ReachNetwork(g.learn.ReachNetworkConfig(), g.learn.Rng(99))
    other.load(str(path))
    assert np.array_equal(other.goal([0.2, 0.1, 0.5]), net.goal([0.2, 0.1, 0.5]))
    path.write_bytes(path.read_bytes()[:20])
    with pytest.raises(g.FormatError, match="reach.bin"):
        other.load(str(path))


def test_perturbation_network_samples_three_values():
    net = g.learn.PerturbationNetwork(g.learn.PerturbationNetworkConfig(), g.learn.Rng(1))
    s = net.sample([0.2, 0.5, 1.0], 0.1, g.learn.Rng(2))
    assert len(s.perturbation) == 3
    assert all(-0.5 <= v <= 0.5 for v in s.perturbation)
    assert len(s.activity) == 3 and len(s.activity[0]) == 21


def test_an_exploration_width_narrows_the_picks_and_stage2_config_carries_it():
    net = g.learn.PerturbationNetwork(g.learn.PerturbationNetworkConfig(), g.learn.Rng(1))
    flat, narrow = g.learn.Rng(2), g.learn.Rng(2)
    f = [abs(net.sample([0.2, 0.5, 1.0], 0.5, flat).perturbation[0]) for _ in range(400)]
    w = [
        abs(net.sample([0.2, 0.5, 1.0], 0.5, narrow, [0.05, 0, 0]).perturbation[0])
        for _ in range(400)
    ]
    assert np.mean(w) < 0.1 < 0.2 < np.mean(f)
    with pytest.raises(g.ConfigError, match="width"):
        net.sample([0.2, 0.5, 1.0], 0.5, g.learn.Rng(3), [0, -1, 0])
    from graspling.study import apply_overrides

    assert list(g.experiment.ExperimentConfig().stage2.exploration_width) == [0, 0, 0]
    c = apply_overrides(
        g.experiment.ExperimentConfig().to_json(), ["stage2.exploration_width=[0.1,0.4,0.4]"]
    )
    assert list(c.stage2.exploration_width) == [0.1, 0.4, 0.4]
    with pytest.raises(g.ConfigError, match="stage2.exploration_width"):
        apply_overrides(
            g.experiment.ExperimentConfig().to_json(), ["stage2.exploration_width=[0,-1,0]"]
        )


def test_annealing_schedule_starts_high():
    sched = g.learn.AnnealingSchedule(g.learn.stage1_reach_noise())
    assert sched.value(0) > sched.value(100) > sched.value(300)
