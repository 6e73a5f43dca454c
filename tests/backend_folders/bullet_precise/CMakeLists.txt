# A backend added by this folder alone (docs/backends.md, "Adding a backend"): the Bullet
# engine registered a second time as "bullet_precise", with its own defaults (60 solver
# iterations, the controller's untuned gains). Built for the tests only, as a plugin that
# default_registry() does not load; ctest runs the backend contract suite on it
# (backends.bullet_precise).
graspling_backend(bullet_precise PKG_CONFIG bullet-float64 EXTENDS bullet PLUGIN_ONLY
                  REGISTER graspling::bullet_precise::register_bullet_precise_backend
                  TESTS "[contract]"
                  REASON "the test of a backend added as one folder")
