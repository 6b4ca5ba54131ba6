cmake_minimum_required(VERSION 3.22)
project(drlab VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the refinement engines are benchmarked and the CI runs the
# full test suite in well under its time limit only with optimisation on.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DRLAB_WERROR "Treat warnings as errors" OFF)
option(DRLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DRLAB_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(DRLAB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(DRLAB_COUNT_PREDICATES "Count predicate calls and exact fallbacks (run.json engine_report.predicates)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# Byte-identical outputs on every machine: never let the compiler fuse a*b+c into an FMA
# (GCC does so by default whenever the target has FMA), which would change rounded
# constructions and so the coordinates of Steiner points and generated inputs.
add_compile_options(-ffp-contract=off)
if(DRLAB_WERROR)
  add_compile_options(-Werror)
endif()
option(DRLAB_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; with address and undefined-behaviour sanitizers)" OFF)
# -fno-sanitize-recover: undefined behaviour stops the process (a failed test, a fuzzer crash
# with its reproducer), not a line in a log nobody reads.
# -no-pie (executables at a fixed address) in these builds only: a sanitized, coverage-instrumented
# `drlab` is a 77 MB position-independent executable with 430,000 relative relocations (ASan's
# global descriptors, the coverage PC table), which the dynamic loader applies, page by page, at
# every start: 92 ms a process against 76 ms without them (`perf stat -r 10 drlab --version`,
# leak checking on), and the test command starts thousands of them (issue 25 req 5). The
# objects are the same (still compiled position-independent); ASan supports fixed-address
# executables on x86-64. The release build keeps its PIE.
if(DRLAB_SANITIZE OR DRLAB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -no-pie)
endif()
if(DRLAB_COUNT_PREDICATES)
  add_compile_definitions(DRLAB_COUNT_PREDICATES)
endif()
if(DRLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DRLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
endif()
# Coverage feedback for libFuzzer (-fsanitize=fuzzer-no-link) in the libraries the fuzz targets
# link (fuzz/CMakeLists.txt) and in the targets themselves; only the targets link libFuzzer's
# main. Not in the test suites, the CLI, the generators or the search, which no fuzz target
# runs: the instrumentation is about a sixth of a file's compile time (engine/engines/
# registry.cpp: 53.9 s of CPU with it, 46.1 without) and a cost at every comparison at run time,
# and the suites are half of the sanitizer build's files (issue 25 req 5).
function(drlab_fuzz_coverage target)
  if(DRLAB_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()
# The sanitizer build's executables are large (a sanitized drlab is 77 MB): LLVM's lld links one
# in 0.66 s against GNU ld's 2.6 s (the same objects), for each of the build's two dozen links.
# Used when clang is the compiler and ld.lld is installed (scripts/install-deps.sh: lld).
if((DRLAB_SANITIZE OR DRLAB_FUZZ) AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  find_program(DRLAB_LLD ld.lld)
  if(DRLAB_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
# Precompiled headers (issue 25 req 5): most of the compile time of the verifier, the command
# line and the test suites is parsing the same third-party headers (nlohmann/json, Boost's GMP
# backend, CLI11, GoogleTest: 130,000 to 230,000 preprocessed lines a file) again in every file.
# Each target below parses them once into its own PCH (never shared between targets, so that it
# is made with exactly that target's flags). Only third-party and standard headers that the
# target's files include anyway go in, never drlab's own: the objects are the same code
# (compared object by object in the build measurements of issue 25), only made sooner.
option(DRLAB_PCH "Precompile the third-party headers of the targets with many files (compile time only)" ON)
set(DRLAB_PCH_STD <algorithm> <cmath> <map> <optional> <string> <unordered_map> <vector>)
function(drlab_precompile target)
  if(DRLAB_PCH)
    target_precompile_headers(${target} PRIVATE ${DRLAB_PCH_STD} ${ARGN})
  endif()
endfunction()

# Debug builds bracket every triangulation operation with the consistency self-check.
add_compile_definitions($<$<CONFIG:Debug>:DRLAB_CHECK_CONSISTENCY>)

# The run-time libraries linked into the executables rather than loaded beside them (issue 25
# req 1: whole-process peak memory against Triangle). Of a 23 MB `drlab mesh` of the 50k
# coastline, 7.7 MB were code and relocated data of shared libraries (libstdc++ 1.8 MB,
# libm 0.7, libmpfr and libgmp 0.8, ld.so and libc), each mapped and relocated whole at start;
# linked statically, only the objects drlab uses are in the binary: peak RSS 22.2 MB instead
# of 23.2, the same outputs byte for byte, and 4.8 ms instead of 6.9 to start a process (the
# suites start thousands). GMP and MPFR statically everywhere (every executable, CGAL's
# interface too: its FindGMP and FindMPFR take these cache values); libstdc++ and libgcc
# statically in `drlab` only, whose every dependency is then C (the test and benchmark
# binaries link GoogleTest and Google Benchmark, which bring the shared libstdc++). Off under
# the sanitizers, whose run-time libraries expect the shared ones, and with other compilers.
set(DRLAB_STATIC_RUNTIME_DEFAULT OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT DRLAB_SANITIZE AND NOT DRLAB_FUZZ)
  set(DRLAB_STATIC_RUNTIME_DEFAULT ON)
endif()
option(DRLAB_STATIC_RUNTIME "Link GMP and MPFR statically, and libstdc++ into drlab (gcc, unsanitized)"
       ${DRLAB_STATIC_RUNTIME_DEFAULT})
if(DRLAB_STATIC_RUNTIME)
  foreach(lib gmp gmpxx mpfr)
    string(TOUPPER ${lib} LIB)
    find_library(DRLAB_${LIB}_STATIC NAMES lib${lib}.a)
    if(NOT DRLAB_${LIB}_STATIC)
      message(FATAL_ERROR "DRLAB_STATIC_RUNTIME: lib${lib}.a not found (scripts/install-deps.sh installs it); or -DDRLAB_STATIC_RUNTIME=OFF")
    endif()
    set(${LIB}_LIBRARIES ${DRLAB_${LIB}_STATIC} CACHE FILEPATH "lib${lib} (static: DRLAB_STATIC_RUNTIME)" FORCE)
  endforeach()
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
if(DRLAB_STATIC_RUNTIME)
  set_property(TARGET PkgConfig::GMP PROPERTY INTERFACE_LINK_LIBRARIES ${DRLAB_GMP_STATIC})
  set_property(TARGET PkgConfig::MPFR PROPERTY INTERFACE_LINK_LIBRARIES ${DRLAB_MPFR_STATIC} ${DRLAB_GMP_STATIC})
endif()
# drlab search's derivative-free optimisers (experiments/search/): NLopt's C library, through
# the inline C++ wrapper nlopt.hpp of Debian's libnlopt-cxx-dev. Its libnlopt_cxx adds only the
# two algorithms written in C++ (StoGO, AGS), which the search does not use, and would bring
# the shared libstdc++ back into drlab (DRLAB_STATIC_RUNTIME above).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# The git revision, the compiler and the flags are baked into every JSON output's context
# (engine/core/envelope.h) so that every result names the code that made it and how it was
# compiled; cmake/version.cmake refreshes the revision at every build. The compiler and flags
# are known at configure time and handed to it in build_info.cmake (bracket-quoted, so that
# flags with quotes or semicolons pass through unchanged).
set(DRLAB_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/drlab/version.h)
set(DRLAB_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cmake)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(drlab_compile_options COMPILE_OPTIONS)
string(JOIN " " drlab_cxx_flags ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${drlab_compile_options})
string(STRIP "${drlab_cxx_flags}" drlab_cxx_flags)
file(CONFIGURE OUTPUT ${DRLAB_BUILD_INFO} CONTENT
"set(DRLAB_CXX_COMPILER_ID [==[${CMAKE_CXX_COMPILER_ID}]==])
set(DRLAB_CXX_COMPILER_VERSION [==[${CMAKE_CXX_COMPILER_VERSION}]==])
set(DRLAB_BUILD_TYPE [==[${CMAKE_BUILD_TYPE}]==])
set(DRLAB_CXX_FLAGS [==[${drlab_cxx_flags}]==])
" @ONLY)
add_custom_target(drlab_version ALL
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_SOURCE_DIR} -DOUT_FILE=${DRLAB_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DBUILD_INFO=${DRLAB_BUILD_INFO}
          -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${DRLAB_VERSION_HEADER}
  COMMENT "drlab version header")
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_SOURCE_DIR} -DOUT_FILE=${DRLAB_VERSION_HEADER}
                -DPROJECT_VERSION=${PROJECT_VERSION} -DBUILD_INFO=${DRLAB_BUILD_INFO}
                -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)

# --- libraries, one per layer; arrows point one way: core <- kernel <- mesh <- ... ----------
file(GLOB DRLAB_CORE_SOURCES CONFIGURE_DEPENDS engine/core/*.cpp)
add_library(drlab_core STATIC ${DRLAB_CORE_SOURCES})
target_include_directories(drlab_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(drlab_core PUBLIC nlohmann_json::nlohmann_json)
add_dependencies(drlab_core drlab_version)
drlab_fuzz_coverage(drlab_core)
# Four of its seven files include nlohmann/json (engine/core/envelope.h, json_input.h, ...).
drlab_precompile(drlab_core <nlohmann/json.hpp>)

file(GLOB DRLAB_KERNEL_SOURCES CONFIGURE_DEPENDS engine/kernel/*.cpp)
add_library(drlab_kernel STATIC ${DRLAB_KERNEL_SOURCES})
target_link_libraries(drlab_kernel PUBLIC drlab_core PRIVATE CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR)
target_link_libraries(drlab_kernel PUBLIC Boost::boost)
# Boost 1.74's Geometry includes one of Boost's own deprecated headers (a #pragma message,
# not our code); silence that note so that the build output shows only our diagnostics.
target_compile_definitions(drlab_kernel PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
drlab_fuzz_coverage(drlab_kernel)

# Descriptive measurements of inputs (drlab info) above the kernel, which keeps predicates and
# constructions only.
file(GLOB DRLAB_INSPECT_SOURCES CONFIGURE_DEPENDS engine/inspect/*.cpp)
add_library(drlab_inspect STATIC ${DRLAB_INSPECT_SOURCES})
target_link_libraries(drlab_inspect PUBLIC drlab_kernel)
target_compile_definitions(drlab_inspect PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)  # as for drlab_kernel
drlab_fuzz_coverage(drlab_inspect)

file(GLOB DRLAB_MESH_SOURCES CONFIGURE_DEPENDS engine/mesh/*.cpp)
add_library(drlab_mesh STATIC ${DRLAB_MESH_SOURCES})
target_link_libraries(drlab_mesh PUBLIC drlab_kernel PRIVATE CGAL::CGAL)
drlab_fuzz_coverage(drlab_mesh)

file(GLOB DRLAB_ENGINE_SOURCES CONFIGURE_DEPENDS engine/engines/*.cpp engine/engines/cgal/*.cpp engine/refine/*.cpp)
add_library(drlab_engines STATIC ${DRLAB_ENGINE_SOURCES})
# Threads: the event log formats and writes on a writer thread (engine/refine/events.h).
find_package(Threads REQUIRED)
target_link_libraries(drlab_engines PUBLIC drlab_mesh Threads::Threads PRIVATE CGAL::CGAL)
drlab_fuzz_coverage(drlab_engines)
# Nine of its eleven files include nlohmann/json (engine.h, registry.h) and seven CGAL's Gmpq
# (engine/kernel/constructions.h, the policies' and the refiner's segment parameters).
drlab_precompile(drlab_engines <nlohmann/json.hpp> <CGAL/Gmpq.h>)

# The verifier meets the engine only through core types: it links drlab_core and never
# drlab_kernel or drlab_mesh, so it cannot reuse the engine's geometry by accident.
file(GLOB_RECURSE DRLAB_VERIFY_SOURCES CONFIGURE_DEPENDS verify/*.cpp)
# The replay's CGAL triangulation (issue #22 req 1) is compiled alone, with CGAL's options
# (-frounding-math among them), so that they reach that one file and not the whole verifier.
list(FILTER DRLAB_VERIFY_SOURCES EXCLUDE REGEX "verify/events/replay_triangulation\\.cpp$")
if(DRLAB_VERIFY_SOURCES)
  add_library(drlab_verify_cgal OBJECT verify/events/replay_triangulation.cpp)
  target_link_libraries(drlab_verify_cgal PRIVATE drlab_core CGAL::CGAL Boost::boost PkgConfig::GMP PkgConfig::MPFR)
  add_library(drlab_verify STATIC ${DRLAB_VERIFY_SOURCES} $<TARGET_OBJECTS:drlab_verify_cgal>)
  target_link_libraries(drlab_verify PUBLIC drlab_core Boost::boost PkgConfig::GMP PkgConfig::MPFR Threads::Threads)
  drlab_fuzz_coverage(drlab_verify_cgal)
  drlab_fuzz_coverage(drlab_verify)
  target_compile_definitions(drlab_verify PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)  # Boost.Geometry, as for drlab_kernel
  drlab_precompile(drlab_verify <nlohmann/json.hpp> <boost/multiprecision/gmp.hpp>)
endif()

file(GLOB DRLAB_GENERATOR_SOURCES CONFIGURE_DEPENDS generators/*.cpp)
if(DRLAB_GENERATOR_SOURCES)
  add_library(drlab_generators STATIC ${DRLAB_GENERATOR_SOURCES})
  # Generators use the kernel only: its exact predicates and the PSLG validation drlab applies to
  # every input (README, "Layout"); nothing above it.
  target_link_libraries(drlab_generators PUBLIC drlab_core drlab_kernel)
  drlab_precompile(drlab_generators <nlohmann/json.hpp>)
endif()

# The suite runner (drlab suite, issue #13) drives drlab's own subcommands as child processes
# and reads back their files and JSON, as a cluster scheduler would: it links drlab_core only.
file(GLOB DRLAB_SUITE_SOURCES CONFIGURE_DEPENDS experiments/suite/*.cpp)
add_library(drlab_suite STATIC ${DRLAB_SUITE_SOURCES})
target_link_libraries(drlab_suite PUBLIC drlab_core)
drlab_fuzz_coverage(drlab_suite)
drlab_precompile(drlab_suite <nlohmann/json.hpp>)  # four of its five files include it (suite.h)

# drlab search (issue 23): NLopt's methods behind one interface, and searches whose evaluations
# are suite cases run by the suite runner above; like it, it links drlab_core and nothing above.
file(GLOB DRLAB_SEARCH_SOURCES CONFIGURE_DEPENDS experiments/search/*.cpp)
add_library(drlab_search STATIC ${DRLAB_SEARCH_SOURCES})
target_link_libraries(drlab_search PUBLIC drlab_suite drlab_core PkgConfig::NLOPT Threads::Threads)
# fuzz/fuzz_json_readers.cpp reads search configurations.
drlab_fuzz_coverage(drlab_search)

# The MPI launcher of suites (docs/suite.md): each rank runs one shard through drlab suite,
# rank 0 merges. Open MPI comes from Debian (scripts/install-deps.sh); without it the
# launcher is not built and the Slurm and shell routes remain.
find_package(MPI COMPONENTS CXX QUIET)
# A fuzzing-only build (scripts/fuzz.sh on its own) needs no launcher; the test command's
# sanitizer build has the fuzz targets and the suites in one directory, and test_cli runs it.
if(MPI_CXX_FOUND AND (DRLAB_BUILD_TESTS OR NOT DRLAB_FUZZ))
  add_executable(drlab-suite-mpi experiments/suite/mpi/drlab_suite_mpi.cpp)
  target_link_libraries(drlab-suite-mpi PRIVATE MPI::MPI_CXX)
  # Open MPI is a black box here, as CGAL's mesher is to the cgal peer: its plugins keep
  # allocations at exit that LeakSanitizer reports from dlopen'd modules it cannot name (so no
  # suppression can match them). The launcher is therefore built without the sanitizers; the
  # drlab processes it starts are the sanitized ones.
  foreach(property COMPILE_OPTIONS LINK_OPTIONS)
    get_target_property(options drlab-suite-mpi ${property})
    if(options)
      list(FILTER options EXCLUDE REGEX "sanitize")
      set_property(TARGET drlab-suite-mpi PROPERTY ${property} ${options})
    endif()
  endforeach()
endif()

file(GLOB DRLAB_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(drlab ${DRLAB_CLI_SOURCES})
target_link_libraries(drlab PRIVATE drlab_engines drlab_inspect drlab_suite drlab_search CLI11::CLI11)
if(DRLAB_STATIC_RUNTIME)
  target_link_options(drlab PRIVATE -static-libstdc++ -static-libgcc)
endif()
drlab_precompile(drlab <filesystem> <iostream> <CLI/CLI.hpp> <nlohmann/json.hpp> <boost/multiprecision/gmp.hpp>)
# The command line's own files at -O1 in the gcc Release build, as the test suites' (tests/
# CMakeLists.txt): they parse options and call the libraries, where every stage that is timed
# runs (reading, validation, meshing, writing, verifying: all -O3). At -O3 they were a sixth of
# the main job's build (issue 25 req 5: 107 s of 657 s of CPU; cli/cmd_mesh.cpp 13 s, 65 % of
# it optimisation).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(drlab PRIVATE $<$<CONFIG:Release>:-O1>)
endif()
if(TARGET drlab_verify)
  target_link_libraries(drlab PRIVATE drlab_verify)
endif()
if(TARGET drlab_generators)
  target_link_libraries(drlab PRIVATE drlab_generators)
endif()

if(DRLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRLAB_BUILD_BENCHMARKS)
  add_subdirectory(experiments/bench)
endif()
if(DRLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
