deal_ii_pickup_tests()
# OpenMPI refuses to start as root (CI containers) without these.
get_property(_initial_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_initial_tests} PROPERTIES ENVIRONMENT
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
