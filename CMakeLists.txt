cmake_minimum_required(VERSION 3.25)
project(fiberdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIBERDEM_WERROR "Treat compiler warnings as errors" OFF)
option(FIBERDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIBERDEM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FIBERDEM_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(FIBERDEM_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(FIBERDEM_FUZZ "Build the libFuzzer targets of fuzz/ with ASan and UBSan (clang only)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C CXX HL)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)

# Common flags for every fiberdem target.
add_library(fiberdem_options INTERFACE)
target_compile_options(fiberdem_options INTERFACE -Wall -Wextra -Wpedantic)
if(FIBERDEM_WERROR)
  target_compile_options(fiberdem_options INTERFACE -Werror)
endif()
# Undefined behaviour stops the program (the default would print and go on, and a test
# would pass).
if(FIBERDEM_SANITIZE)
  target_compile_options(fiberdem_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fiberdem_options INTERFACE -fsanitize=address,undefined)
  # Sanitizers raise the rate of false -Wmaybe-uninitialized warnings (GCC's manual,
  # "Program Instrumentation Options"); GCC 12 gives one inside libstdc++'s own <regex>
  # (a std::function moved in _NFA::_M_insert_lookahead). The Release build keeps the
  # warning as an error, and ASan + UBSan catch the real thing at run time.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(fiberdem_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(FIBERDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FIBERDEM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  target_compile_options(fiberdem_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fiberdem_options INTERFACE -fsanitize=address,undefined)
endif()
if(FIBERDEM_NATIVE)
  # On AVX-512 machines GCC 12 warns "'__Y' may be used uninitialized" inside its own
  # avx512fintrin.h (_mm512_undefined_pd, reached through Eigen's AVX-512 reductions): a
  # false positive in a system header that -Werror would turn into a failed build. Kept a
  # warning, not an error, for this option only.
  target_compile_options(fiberdem_options INTERFACE -march=native -Wno-error=maybe-uninitialized)
endif()
target_include_directories(fiberdem_options INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fiberdem_options INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)

# Version and git hash, refreshed at every build (not only at configure time).
add_custom_target(fiberdem_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/fiberdem_version.h
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/fiberdem_version.h)

# One static library per layer; dependencies point down (see docs/architecture.md).
function(fiberdem_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX ".*/main\\.cpp$")
  if(srcs)
    add_library(fiberdem_${name} STATIC ${srcs})
    target_link_libraries(fiberdem_${name} PUBLIC fiberdem_options ${L_DEPS})
  else()
    add_library(fiberdem_${name} INTERFACE)
    target_link_libraries(fiberdem_${name} INTERFACE fiberdem_options ${L_DEPS})
  endif()
endfunction()

fiberdem_layer(core)
fiberdem_layer(analysis DEPS fiberdem_core)
fiberdem_layer(contact DEPS fiberdem_core)
fiberdem_layer(fiber DEPS fiberdem_core)
fiberdem_layer(boundary DEPS fiberdem_core fiberdem_contact)
# HDF5 (C and C++ API, and the high-level library for H5LTpath_valid) as one interface target.
add_library(fiberdem_hdf5 INTERFACE)
target_include_directories(fiberdem_hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fiberdem_hdf5 INTERFACE ${HDF5_DEFINITIONS})
target_link_libraries(fiberdem_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_HL_LIBRARIES}
                      ${HDF5_LIBRARIES})

# Version and git hash header, as an interface target the drivers depend on.
add_library(fiberdem_version INTERFACE)
target_include_directories(fiberdem_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(fiberdem_version fiberdem_version_header)

fiberdem_layer(io DEPS fiberdem_core fiberdem_fiber fiberdem_contact fiberdem_boundary
               yaml-cpp fiberdem_hdf5 spdlog::spdlog fmt::fmt)
fiberdem_layer(drivers DEPS fiberdem_analysis fiberdem_io fiberdem_fiber fiberdem_contact fiberdem_boundary fiberdem_core
               fiberdem_version)
if(TARGET fiberdem_drivers)
  add_dependencies(fiberdem_drivers fiberdem_version_header)
endif()

add_executable(fiberdem drivers/main.cpp)
target_link_libraries(fiberdem PRIVATE fiberdem_drivers CLI11::CLI11)
set_target_properties(fiberdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(FIBERDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FIBERDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FIBERDEM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

install(TARGETS fiberdem RUNTIME DESTINATION bin)
install(DIRECTORY tools/ DESTINATION share/fiberdem/tools USE_SOURCE_PERMISSIONS)
install(DIRECTORY configs/ DESTINATION share/fiberdem/configs)
