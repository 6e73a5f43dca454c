# The ODE backend: the Open Dynamics Engine 0.16 (double precision, dWorldQuickStep).
graspling_backend(ode PKG_CONFIG ode REGISTER graspling::ode::register_ode_backend)
