# The Bullet backend: Bullet 3 (btDiscreteDynamicsWorld, sequential impulses) in double
# precision, deliberately: the pad cubes are millimetre-sized and a resting cylinder rolls off
# its support in single precision (docs/engine_notes.md #3).
graspling_backend(bullet PKG_CONFIG bullet-float64
                  REGISTER graspling::bullet::register_bullet_backend)
