# deal.II's test harness: <name>.prm[.in] runs the kessel executable with the
# parameter file, <name>.cc links the library; <name>.output is the
# reference, compared by numdiff (absolute 1e-6, relative 1e-8).
set(TEST_LIBRARIES kessel)
set(TEST_TARGET kessel-bin)
# Parameter files (.prm.in) see @KESSEL_DATA@ and @SOURCE_DIR@;
# .cc tests see the macros KESSEL_DATA and KESSEL_SOURCE_DIR.
add_compile_definitions(KESSEL_DATA="${KESSEL_DATA}"
                        KESSEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Each area calls this after picking up its tests: OpenMPI refuses to start
# as root (CI containers) without the first two; the references cannot hold
# the run header's git revision (tests/cli/reproducible checks the header).
function(kessel_test_environment)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  if(_tests)
    set_tests_properties(${_tests} PROPERTIES ENVIRONMENT
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;KESSEL_NO_RUN_HEADER=1")
  endif()
endfunction()
foreach(_area base lumped periodicity oned network threed initial)
  add_subdirectory(${_area})
endforeach()

# Command-line behaviour (exit codes, messages, no lost results), each a
# shell script tests/cli/<name>.sh run with the kessel executable.
foreach(_script failed_runs_keep_results mesh_and_network pipeline_aorta
        example_3d bad_inputs reproducible checkpoint_restart oned_checkpoint
        zerod_checkpoint parameter_reference guide_examples self_contained
        many_outlets simvascular_project svmultiphysics_case help
        step_recovery pipeline_resume coronary_outlet nonlinear_lpn_outlet
        preconditioner_reuse closed_loop centerline)
  add_test(NAME cli/${_script}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/${_script}.sh
            $<TARGET_FILE:kessel-bin>)
  set_tests_properties(cli/${_script} PROPERTIES
    ENVIRONMENT "KESSEL_DATA=${KESSEL_DATA}")
endforeach()
