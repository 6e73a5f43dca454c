import graspling


def pytest_generate_tests(metafunc):
    # Tests taking a `backend` argument run once per backend of this build.
    if "backend" in metafunc.fixturenames:
        metafunc.parametrize("backend", graspling.physics.available_backends())
