find_package(Catch2 2 REQUIRED)
include(Catch)

# One test binary; each test file mirrors the unit it tests. Catch2's discovery makes
# every TEST_CASE its own ctest test.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fiberdem_tests ${test_sources})
target_link_libraries(fiberdem_tests PRIVATE fiberdem_drivers Catch2::Catch2)
target_compile_definitions(fiberdem_tests PRIVATE
  FIBERDEM_BINARY="$<TARGET_FILE:fiberdem>"
  FIBERDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fiberdem_tests fiberdem)
catch_discover_tests(fiberdem_tests
  TEST_PREFIX "fiberdem:"
  PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2"
  DISCOVERY_TIMEOUT 30)

# Python checks of result files through h5py (the way users read them).
find_program(FIBERDEM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FIBERDEM_SYSTEM_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${python_tests})
    get_filename_component(stem ${t} NAME_WE)
    add_test(NAME fiberdem:python:${stem}
             COMMAND ${FIBERDEM_SYSTEM_PYTHON} ${t} $<TARGET_FILE:fiberdem> ${PROJECT_SOURCE_DIR})
    set_tests_properties(fiberdem:python:${stem} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
  endforeach()
endif()
