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

# The layers: one library per folder of src/, footbench_<folder> (cmake/layers.cmake). A folder's
# code may include only its own headers and those of the folders on its line, and of theirs,
# transitively: any other include of a project header fails to compile. Lowest first; one line per
# folder with the folders it includes. Add a dependency = edit that folder's line (and the table of
# docs/architecture.md).
include(cmake/layers.cmake)
footbench_layer(util)
footbench_layer(io          util)
footbench_layer(signal)
footbench_layer(laws        io util)
footbench_layer(model       io laws util)
footbench_layer(multibody   model)
footbench_layer(forces      laws model multibody)
footbench_layer(dynamics    forces laws model multibody)
footbench_layer(equilibrium forces laws model multibody)
footbench_layer(gait        forces io laws model multibody signal)
footbench_layer(ocp         io)
footbench_layer(experiments equilibrium io laws model)
footbench_layer(predict     dynamics gait io laws model multibody ocp)
footbench_layer(report      experiments gait io model ocp predict util)
footbench_layer(plot        experiments gait io laws model multibody util)
footbench_layer(fit         equilibrium experiments io laws model plot report util)
footbench_layer(sweep       experiments fit io model plot predict util)
footbench_layer(cli         experiments fit gait io model ocp plot predict report sweep)
if(NOT FOOTBENCH_GIT_REVISION_LAYER)
  message(FATAL_ERROR "no folder of src/ has git_revision.hpp, which the generated git_revision.cpp defines")
endif()

# The third-party libraries each folder includes: PUBLIC where one of its headers does.
footbench_layer_libraries(io          PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus pugixml::pugixml)
footbench_layer_libraries(signal      PUBLIC Eigen3::Eigen)
footbench_layer_libraries(model       PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus)
footbench_layer_libraries(multibody   PUBLIC Eigen3::Eigen)
footbench_layer_libraries(dynamics    PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres)
footbench_layer_libraries(equilibrium PUBLIC Ceres::ceres PRIVATE NLopt::nlopt)
footbench_layer_libraries(gait        PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# Only src/ocp/ipopt_solver.cpp includes IPOPT's headers.
footbench_layer_libraries(ocp         PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
footbench_layer_libraries(predict     PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE Ceres::ceres)
footbench_layer_libraries(report      PUBLIC nlohmann_json::nlohmann_json)
# gnuplot-iostream (src/plot/figure.cpp) is Boost iostreams and filesystem.
footbench_layer_libraries(plot        PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json
                                      Boost::iostreams Boost::filesystem Boost::system)
footbench_layer_libraries(fit         PUBLIC nlohmann_json::nlohmann_json PRIVATE NLopt::nlopt)
footbench_layer_libraries(sweep       PUBLIC nlohmann_json::nlohmann_json)
footbench_layer_libraries(cli         PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json)

# The order in which every program's link sees the shared libraries (not a use: each layer names what
# it includes, above). Ceres's first, as when all of src/ was one library: its and MUMPS's (under
# IPOPT) BLAS and LAPACK calls then bind to OpenBLAS (libopenblas, through SuiteSparse) and not to
# the libblas/liblapack IPOPT names, which came first otherwise: other rounding than before.
add_library(footbench_link_order INTERFACE)
foreach(lib Ceres::ceres NLopt::nlopt tomlplusplus::tomlplusplus pugixml::pugixml Boost::iostreams
            Boost::filesystem Boost::system PkgConfig::IPOPT)
  target_link_libraries(footbench_link_order INTERFACE $<LINK_ONLY:${lib}>)
endforeach()

# `footbench_core` builds every layer; footbench_src_root gives the tests, benchmarks and fuzz
# targets src/ as include root and the source tree's path.
add_custom_target(footbench_core)
foreach(folder IN LISTS FOOTBENCH_LAYERS)
  add_dependencies(footbench_core footbench_${folder} footbench_${folder}_headers)
endforeach()
add_library(footbench_src_root INTERFACE)
target_include_directories(footbench_src_root INTERFACE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(footbench_src_root INTERFACE FOOTBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# A program's libraries: the top layer (and through it every other), then the link order.
function(footbench_link_program target)
  target_link_libraries(${target} PRIVATE footbench_cli footbench_link_order)
endfunction()

add_executable(footbench src/cli/main.cpp)
target_compile_options(footbench PRIVATE ${FOOTBENCH_WARNINGS})
target_include_directories(footbench PRIVATE ${FOOTBENCH_LAYER_ROOT}/cli)
footbench_link_program(footbench)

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
target_link_libraries(footbench_fuzz_targets PUBLIC footbench_src_root footbench_cli)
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
# Boost: also the tests' gzip reader of the plot fixtures (tests/plot/plot_fixture.hpp).
footbench_link_program(footbench_tests)
target_link_libraries(footbench_tests PRIVATE footbench_src_root GTest::gtest GTest::gtest_main GTest::gmock
  footbench_simbody_oracle Boost::iostreams Boost::filesystem Boost::system)
target_compile_definitions(footbench_tests PRIVATE
  FOOTBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}"
  FOOTBENCH_CLI="$<TARGET_FILE:footbench>")
add_dependencies(footbench_tests footbench)
gtest_discover_tests(footbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The layers hold (cmake/layers.cmake), each a build of a small target in this tree: an include of
# a folder its layer does not declare fails with that header not found (io including cli/), an
# include of a declared folder compiles (predict including ocp/, model/, and forces/ through
# dynamics/). The instrumented builds leave them out (the layering is the normal build's business).
if(NOT FOOTBENCH_SANITIZE AND NOT FOOTBENCH_FUZZ)
  add_library(footbench_layer_probe_forbidden OBJECT EXCLUDE_FROM_ALL tests/layers/forbidden_include.cpp)
  footbench_in_layer(footbench_layer_probe_forbidden io)
  add_library(footbench_layer_probe_allowed OBJECT EXCLUDE_FROM_ALL tests/layers/allowed_include.cpp)
  target_compile_options(footbench_layer_probe_allowed PRIVATE ${FOOTBENCH_WARNINGS})
  footbench_in_layer(footbench_layer_probe_allowed predict)
  set(probe ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR})
  add_test(NAME Layers.AnUndeclaredIncludeFailsToCompile
           COMMAND ${probe} -DTARGET=footbench_layer_probe_forbidden -DEXPECT=missing
                   -DHEADER=cli/exit_status.hpp -P ${CMAKE_SOURCE_DIR}/tests/layers/expect_build.cmake)
  add_test(NAME Layers.ADeclaredIncludeCompiles
           COMMAND ${probe} -DTARGET=footbench_layer_probe_allowed -DEXPECT=success
                   -P ${CMAKE_SOURCE_DIR}/tests/layers/expect_build.cmake)
  set_tests_properties(Layers.AnUndeclaredIncludeFailsToCompile Layers.ADeclaredIncludeCompiles
                       PROPERTIES RESOURCE_LOCK footbench_build_tree TIMEOUT 900)
endif()

# Benchmark programs (speed is measured here, never in a test): the static solver and the gait
# module's evaluations.
add_executable(footbench_bench bench/bench_static.cpp)
target_compile_options(footbench_bench PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench_bench PRIVATE footbench_src_root)
footbench_link_program(footbench_bench)
add_executable(footbench_bench_gait bench/bench_gait.cpp)
target_compile_options(footbench_bench_gait PRIVATE ${FOOTBENCH_WARNINGS})
target_link_libraries(footbench_bench_gait PRIVATE footbench_src_root)
footbench_link_program(footbench_bench_gait)
# The solver path of a gait solve (issue 25): it defines MUMPS's dmumps_c to time and read every
# call IPOPT makes (bench/bench_solver.cpp), so that symbol is exported for IPOPT to bind to. The
# libraries in footbench's order: naming IPOPT first put ATLAS's dgemm_ (Ceres's libf77blas) ahead
# of OpenBLAS's for MUMPS, other rounding and speed than `footbench gait predict`.
add_executable(footbench_bench_solver bench/bench_solver.cpp)
target_compile_options(footbench_bench_solver PRIVATE ${FOOTBENCH_WARNINGS})
target_include_directories(footbench_bench_solver SYSTEM PRIVATE /usr/include/mumps_seq)
footbench_link_program(footbench_bench_solver)
target_link_libraries(footbench_bench_solver PRIVATE footbench_src_root ${CMAKE_DL_LIBS})
target_link_options(footbench_bench_solver PRIVATE -Wl,--export-dynamic-symbol=dmumps_c)

# libFuzzer targets, one per reader (tests/fuzz/targets.hpp; run by scripts/fuzz.sh).
if(FOOTBENCH_FUZZ)
  foreach(name model experiment reference law_table osim storage study gait_study iterate trajectory sweep_dir cli)
    add_executable(fuzz_${name} tests/fuzz/fuzz_main.cpp $<TARGET_OBJECTS:footbench_fuzz_targets>)
    target_compile_options(fuzz_${name} PRIVATE ${FOOTBENCH_WARNINGS})
    target_compile_definitions(fuzz_${name} PRIVATE FOOTBENCH_FUZZ_TARGET="${name}")
    footbench_link_program(fuzz_${name})
    target_link_libraries(fuzz_${name} PRIVATE footbench_src_root)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
