# examples/controller: the swing path, the controller's reference, the
# computed-torque swing control at 1 kHz against the simulator (against
# the linear theory of the error), no allocation in the control loop,
# tripod15's gravity compensation against the constrained dynamics.
tripodyn_add_test(test_controller
  SOURCES test_controller.cpp
  LIBS example_controllers)
