# deal.II's test harness: <name>.prm[.in] runs the kessel executable with the
# parameter file, <name>.cc links the library; <name>.output is the
# reference, compared by numdiff (absolute 1e-6, relative 1e-8).
set(TEST_LIBRARIES kessel)
set(TEST_TARGET kessel-bin)
# Parameter files (.prm.in) see @KESSEL_SHARED_DATA@ and @SOURCE_DIR@.
foreach(_area base lumped)
  add_subdirectory(${_area})
endforeach()
