cmake_minimum_required(VERSION 3.20)
project(footbench VERSION 0.1.0 LANGUAGES CXX)

# C++20, warnings on; warnings are errors for the project's own code.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Instrumented builds (scripts/test_sanitizers.sh, scripts/fuzz.sh, docs/fuzzing.md).
set(FOOTBENCH_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize=: address,undefined (ON means that) or thread; empty: none")
option(FOOTBENCH_FUZZ "Also build the libFuzzer targets fuzz_<name> (clang only; tests/fuzz)" OFF)
set(FOOTBENCH_TEST_FILES "" CACHE STRING
    "Build footbench_tests from these files only (;-list relative to tests/, e.g. the parallel tests); empty: every *_test.cpp")
option(FOOTBENCH_WERROR "Treat warnings as errors" ON)

set(FOOTBENCH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion-null)
if(FOOTBENCH_WERROR)
  list(APPEND FOOTBENCH_WARNINGS -Werror)
endif()
if(FOOTBENCH_SANITIZE STREQUAL "ON")
  set(FOOTBENCH_SANITIZE "address,undefined")
endif()
if(FOOTBENCH_SANITIZE AND NOT FOOTBENCH_SANITIZE STREQUAL "OFF")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function) once
    # the sanitizers instrument it; every other warning stays an error.
    list(APPEND FOOTBENCH_WARNINGS -Wno-maybe-uninitialized)
  endif()
  add_compile_options(-fsanitize=${FOOTBENCH_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FOOTBENCH_SANITIZE})
  if(FOOTBENCH_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(FOOTBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FOOTBENCH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer in every object (the sanitizer runtime answers its
  # callbacks in the binaries that do not link libFuzzer, such as the test binary).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
find_package(Boost REQUIRED COMPONENTS iostreams filesystem system)
find_package(GTest REQUIRED)
# Simbody: only the tests use it, as an independent oracle of the body-tree dynamics.
find_package(Simbody REQUIRED)
find_package(benchmark QUIET)
# IPOPT (Debian's coinor-libipopt-dev 3.11.9, with MUMPS) ships only a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Git revision, written into every results manifest: a generated .cpp refreshed at every build
# (rewritten only when the revision changes, so a commit recompiles one file).
set(FOOTBENCH_GIT_REVISION_CPP ${CMAKE_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(footbench_git_revision ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${FOOTBENCH_GIT_REVISION_CPP}
          -P ${CMAKE_SOURCE_DIR}/src/util/git_revision.cmake
  BYPRODUCTS ${FOOTBENCH_GIT_REVISION_CPP}
  COMMENT "git revision")

# The core library: every .cpp under src/ except the CLI entry point.
file(GLOB_RECURSE FOOTBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER FOOTBENCH_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cpp$")
add_library(footbench_core STATIC ${FOOTBENCH_SOURCES} ${FOOTBENCH_GIT_REVISION_CPP})
add_dependencies(footbench_core footbench_git_revision)
target_include_directories(footbench_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(footbench_core PRIVATE ${FOOTBENCH_WARNINGS})
target_compile_definitions(footbench_core PUBLIC
  FOOTBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(footbench_core PUBLIC
  Eigen3::Eigen Ceres::ceres NLopt::nlopt tomlplusplus::tomlplusplus CLI11::CLI11
  nlohmann_json::nlohmann_json pugixml::pugixml
  Boost::iostreams Boost::filesystem Boost::system)
# Only src/ocp/ipopt_solver.cpp includes IPOPT's headers.
target_link_libraries(footbench_core PRIVATE PkgConfig::IPOPT)

add_executable(footbench src/cli/main.cpp)
target_compile_options(footbench PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench PRIVATE footbench_core)

# Tests: one executable, every tests/**/*_test.cpp; slow tests are named Slow*.
enable_testing()
include(GoogleTest)
if(FOOTBENCH_TEST_FILES)
  list(TRANSFORM FOOTBENCH_TEST_FILES PREPEND ${CMAKE_SOURCE_DIR}/tests/ OUTPUT_VARIABLE FOOTBENCH_TEST_SOURCES)
else()
  file(GLOB_RECURSE FOOTBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
endif()
# The fuzz targets (tests/fuzz/targets.hpp) also replay their seeds and findings in the tests.
add_library(footbench_fuzz_targets OBJECT tests/fuzz/targets.cpp)
target_compile_options(footbench_fuzz_targets PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench_fuzz_targets PUBLIC footbench_core)
add_executable(footbench_tests ${FOOTBENCH_TEST_SOURCES} $<TARGET_OBJECTS:footbench_fuzz_targets>)
target_compile_options(footbench_tests PRIVATE ${FOOTBENCH_WARNINGS})
# The Simbody oracle: its headers do not compile as C++20, so it is one C++17 library behind a
# plain interface (tests/multibody/simbody_oracle.hpp).
add_library(footbench_simbody_oracle STATIC tests/multibody/simbody_oracle.cpp)
set_target_properties(footbench_simbody_oracle PROPERTIES CXX_STANDARD 17)
# Debian's Simbody 3.7 is built without NDEBUG and its inline state classes differ with it
# (compiled with -DNDEBUG, realizeTopology() crashes in ListOfDependents): match the library.
target_compile_options(footbench_simbody_oracle PRIVATE -UNDEBUG)
target_include_directories(footbench_simbody_oracle SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(footbench_simbody_oracle PRIVATE ${Simbody_LIBRARIES})
target_link_libraries(footbench_tests PRIVATE footbench_core GTest::gtest GTest::gtest_main GTest::gmock
  footbench_simbody_oracle)
target_compile_definitions(footbench_tests PRIVATE
  FOOTBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}"
  FOOTBENCH_CLI="$<TARGET_FILE:footbench>")
add_dependencies(footbench_tests footbench)
gtest_discover_tests(footbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Benchmark programs (speed is measured here, never in a test): the static solver and the gait
# module's evaluations.
add_executable(footbench_bench bench/bench_static.cpp)
target_compile_options(footbench_bench PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench_bench PRIVATE footbench_core)
add_executable(footbench_bench_gait bench/bench_gait.cpp)
target_compile_options(footbench_bench_gait PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench_bench_gait PRIVATE footbench_core)
# The solver path of a gait solve (issue 25): it defines MUMPS's dmumps_c to time and read every
# call IPOPT makes (bench/bench_solver.cpp), so that symbol is exported for IPOPT to bind to. The
# libraries in footbench's order: naming IPOPT first put ATLAS's dgemm_ (Ceres's libf77blas) ahead
# of OpenBLAS's for MUMPS, other rounding and speed than `footbench gait predict`.
add_executable(footbench_bench_solver bench/bench_solver.cpp)
target_compile_options(footbench_bench_solver PRIVATE ${FOOTBENCH_WARNINGS})
target_include_directories(footbench_bench_solver SYSTEM PRIVATE /usr/include/mumps_seq)
target_link_libraries(footbench_bench_solver PRIVATE footbench_core ${CMAKE_DL_LIBS})
target_link_options(footbench_bench_solver PRIVATE -Wl,--export-dynamic-symbol=dmumps_c)

# libFuzzer targets, one per reader (tests/fuzz/targets.hpp; run by scripts/fuzz.sh).
if(FOOTBENCH_FUZZ)
  foreach(name model experiment reference law_table osim storage study gait_study iterate trajectory sweep_dir cli)
    add_executable(fuzz_${name} tests/fuzz/fuzz_main.cpp $<TARGET_OBJECTS:footbench_fuzz_targets>)
    target_compile_options(fuzz_${name} PRIVATE ${FOOTBENCH_WARNINGS})
    target_compile_definitions(fuzz_${name} PRIVATE FOOTBENCH_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE footbench_core)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
