# Tests of the generated models: closed forms, physics identities, peers.
set(TRIPODYN_MODEL_LIBS tripodyn_model_leg3 tripodyn_model_pendulum2 tripodyn_model_tripod15
    tripodyn_model_tripod12 tripodyn_model_semisimple tripodyn_runtime)
tripodyn_add_test(test_models
  SOURCES test_model_physics.cpp test_closed_forms.cpp test_semisimple_pendulum.cpp
  LIBS ${TRIPODYN_MODEL_LIBS})
tripodyn_add_test(test_models_vs_kdl
  SOURCES test_kdl_peer.cpp
  LIBS ${TRIPODYN_MODEL_LIBS} tripodyn_kdl_peer)
tripodyn_add_test(test_models_vs_ginac
  SOURCES test_ginac_evaluation.cpp
  LIBS ${TRIPODYN_MODEL_LIBS} tripodyn_gen_lib)
tripodyn_add_test(test_thesis_errata
  SOURCES test_thesis_errata.cpp
  LIBS ${TRIPODYN_MODEL_LIBS} tripodyn_gen_lib Boost::headers)
