cmake_minimum_required(VERSION 3.25)
project(semnav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEMNAV_WERROR "Treat warnings as errors (on in CI)" OFF)
option(SEMNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SEMNAV_BUILD_TESTS "Build the *_test.cc unit tests" ON)
option(SEMNAV_BUILD_BENCHMARKS "Build the benchmarks/ programs" ON)
# Why unity batches: most of a translation unit's compile time here is instantiating the same Eigen,
# fmt, nlohmann-json and std templates again; a batch of 8 files does that once (measured: one nav
# batch 13 s CPU against 44 s for its 8 files apart). Code must therefore not reuse a name from an
# anonymous namespace within a module; a collision is a compile error, never silent.
option(SEMNAV_UNITY "Compile the library, the CLI and each module's tests in unity batches" ON)
set(SEMNAV_UNITY_BATCH 8)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# lld links the ~70 executables several times faster than GNU ld (Debian package lld).
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" SEMNAV_HAVE_LLD)
if(SEMNAV_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

include(cmake/SemnavDependencies.cmake)
include(cmake/SemnavFunctions.cmake)

# --- the library: one target, modules are folders under src/semnav/ -----------------------------
# Every .cc below src/semnav that is not a test goes into the library; a new module or file needs no
# CMake edit (CONFIGURE_DEPENDS re-globs on build).
file(GLOB_RECURSE SEMNAV_ALL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/semnav/*.cc")
file(GLOB_RECURSE SEMNAV_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/semnav/*_test.cc")
file(GLOB_RECURSE SEMNAV_TESTING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/semnav/*/testing/*.cc")
set(SEMNAV_LIB_SOURCES ${SEMNAV_ALL_SOURCES})
if(SEMNAV_TEST_SOURCES)
  list(REMOVE_ITEM SEMNAV_LIB_SOURCES ${SEMNAV_TEST_SOURCES})
endif()
if(SEMNAV_TESTING_SOURCES)
  list(REMOVE_ITEM SEMNAV_LIB_SOURCES ${SEMNAV_TESTING_SOURCES})
endif()

configure_file(src/semnav/core/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/semnav/core/version.h" @ONLY)
# The simulator's built-in world, embedded into the binary (re-generated when the YAML changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/office.yaml")
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/data/worlds/office.yaml" SEMNAV_BUILTIN_WORLD_TEXT)
configure_file(cmake/builtin_world.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/semnav/sim/builtin_world_data.h" @ONLY)

add_library(semnav STATIC ${SEMNAV_LIB_SOURCES})
target_include_directories(semnav PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/src"
  "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(semnav PUBLIC ${SEMNAV_DEPENDENCIES})
semnav_set_warnings(semnav)
set_target_properties(semnav PROPERTIES UNITY_BUILD ${SEMNAV_UNITY} UNITY_BUILD_BATCH_SIZE ${SEMNAV_UNITY_BATCH})

# --- the CLI: apps/semnav/main.cc + one *_command.cc per subcommand -----------------------------
file(GLOB SEMNAV_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/semnav/*.cc")
add_executable(semnav_cli ${SEMNAV_APP_SOURCES})
set_target_properties(semnav_cli PROPERTIES OUTPUT_NAME semnav)
target_link_libraries(semnav_cli PRIVATE semnav CLI11::CLI11)
semnav_set_warnings(semnav_cli)
set_target_properties(semnav_cli PROPERTIES UNITY_BUILD ${SEMNAV_UNITY} UNITY_BUILD_BATCH_SIZE ${SEMNAV_UNITY_BATCH})

if(SEMNAV_BUILD_TESTS)
  enable_testing()
  add_library(semnav_testing STATIC ${SEMNAV_TESTING_SOURCES})
  target_link_libraries(semnav_testing PUBLIC semnav GTest::gtest GTest::gmock)
  target_compile_definitions(semnav_testing PUBLIC
    SEMNAV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SEMNAV_CLI_PATH="$<TARGET_FILE:semnav_cli>")
  semnav_set_warnings(semnav_testing)
  set(SEMNAV_TEST_MODULES "")
  foreach(test_source ${SEMNAV_TEST_SOURCES})
    file(RELATIVE_PATH relative "${CMAKE_CURRENT_SOURCE_DIR}/src/semnav" "${test_source}")
    string(REGEX REPLACE "/.*" "" module "${relative}")
    list(APPEND SEMNAV_TEST_MODULES ${module})
    list(APPEND SEMNAV_TESTS_OF_${module} ${test_source})
  endforeach()
  list(REMOVE_DUPLICATES SEMNAV_TEST_MODULES)
  foreach(module ${SEMNAV_TEST_MODULES})
    semnav_add_module_tests(${module} ${SEMNAV_TESTS_OF_${module}})
  endforeach()
endif()

if(SEMNAV_BUILD_BENCHMARKS)
  file(GLOB SEMNAV_BENCHMARK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cc")
  foreach(bench_source ${SEMNAV_BENCHMARK_SOURCES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} ${bench_source})
    target_link_libraries(${bench_name} PRIVATE semnav benchmark::benchmark)
    semnav_set_warnings(${bench_name})
  endforeach()
endif()
