find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per module, mirroring the source tree. DRLAB_SHARED_DATA points
# at ../shared/data (the public example inputs; CI has it beside the clone).
get_filename_component(DRLAB_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

# COST (optional): ctest -j starts the tests of higher cost first. A fresh clone has no
# CTestCostData.txt, so without it ctest runs the tests in the order they are listed and the
# longest (the search's known answers, the suite and thesis tests: minutes under the sanitizers)
# would start last with one core idle beside them (issue 25: the test command's time).
function(drlab_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # The suites' own files at -O1 in the gcc Release build (the libraries they test stay at -O3,
  # the benchmarked code): their work is in the libraries, and their files are half of the test
  # command's gcc build (issue 25 req 5: tests/cli/test_cli.cpp 13.3 s of CPU at -O3, 8.2 at
  # -O1; tests/verify/test_theorems.cpp 7.1 and 5.7).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
  target_compile_definitions(${name} PRIVATE
    DRLAB_SHARED_DATA="${DRLAB_SHARED_DATA}"
    DRLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DRLAB_BINARY="$<TARGET_FILE:drlab>")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 COST ${T_COST})
endfunction()

foreach(module core kernel inspect mesh verify generators engines cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  # Built apart (below): it makes its inputs with the engines' augmenters.
  list(FILTER sources EXCLUDE REGEX "test_theorems_augment\\.cpp$|test_event_checks\\.cpp$|test_event_replay_rederive\\.cpp$|test_golden_reports\\.cpp$|test_exact_input_runs\\.cpp$")
  if(sources)
    set(libs drlab_core)
    if(module STREQUAL "kernel")
      set(libs drlab_kernel)
    elseif(module STREQUAL "inspect")
      set(libs drlab_inspect)
    elseif(module STREQUAL "mesh")
      set(libs drlab_mesh CGAL::CGAL)
    elseif(module STREQUAL "verify")
      # Linked without any engine library: the verifier's independence is enforced at link time.
      set(libs drlab_verify)
    elseif(module STREQUAL "generators")
      set(libs drlab_generators drlab_verify drlab_inspect)
    elseif(module STREQUAL "engines")
      set(libs drlab_engines drlab_generators drlab_verify drlab_inspect)
    elseif(module STREQUAL "cli")
      set(libs drlab_core nlohmann_json::nlohmann_json)
    endif()
    set(cost 0)
    if(module STREQUAL "cli")  # its tests run drlab as child processes: the slowest suite
      set(cost 20)
    endif()
    drlab_test(test_${module} SOURCES ${sources} LIBS ${libs} COST ${cost})
    list(LENGTH sources n_sources)
    # A PCH pays for itself from about three files (CMakeLists.txt, DRLAB_PCH). Not test_cli:
    # with it, gcc 12 inlines test_cli.cpp's std::string concatenations differently and prints
    # its known false -Wstringop-overflow / array-bounds warning there (twice), not printed without.
    if(n_sources GREATER 2 AND NOT module STREQUAL "cli")
      set(pch <filesystem> <fstream> <sstream> <gtest/gtest.h> <nlohmann/json.hpp>)
      if(module MATCHES "^(verify|generators|engines)$")  # their files include the verifier's exact.h
        list(APPEND pch <boost/multiprecision/gmp.hpp>)
      endif()
      drlab_precompile(test_${module} ${pch})
    endif()
    if(module STREQUAL "cli")
      add_dependencies(test_cli drlab)
      # The suite's MPI launcher, run under mpirun by test_suite.cpp ("" when not built).
      if(TARGET drlab-suite-mpi)
        add_dependencies(test_cli drlab-suite-mpi)
        target_compile_definitions(test_cli PRIVATE DRLAB_SUITE_MPI="$<TARGET_FILE:drlab-suite-mpi>")
      else()
        target_compile_definitions(test_cli PRIVATE DRLAB_SUITE_MPI="")
      endif()
    endif()
  endif()
endforeach()

# Chapter IV's theorem checks (verify/theorems/augmentation.h) on the engines' augmenter outputs:
# the engines and generators only make the PSLGs the checks read; drlab_verify itself still
# links no engine code (test_verify above proves that at link time).
drlab_test(test_theorems_augment SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/verify/test_theorems_augment.cpp
           LIBS drlab_verify drlab_engines drlab_generators)
# The event log's replay and the per-event checks (issue #12): hand-made logs, and the engines'
# own logs (the engines make them; the replay and the checks are drlab_verify's alone).
drlab_test(test_event_checks SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/verify/test_event_checks.cpp
           LIBS drlab_verify drlab_engines drlab_generators)

# The engines on pythagorean-fans inputs, where the grading checks' hypotheses hold exactly
# (issue 22 requirement 2): the engines and generators make the runs, drlab_verify decides them.
drlab_test(test_exact_input_runs SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/verify/test_exact_input_runs.cpp
           LIBS drlab_verify drlab_engines drlab_generators)

# Issue #22 req 1: the replay re-derives every event: real engine logs pass, each kind of false
# claim fails.
drlab_test(test_event_replay_rederive SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/verify/test_event_replay_rederive.cpp
           LIBS drlab_verify drlab_engines drlab_generators)

# Golden verify reports (issue #21): the engines' golden meshes and logs verified, the reports
# compared with the frozen ones; the generators only remake the inputs.
drlab_test(test_verify_golden SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/verify/test_golden_reports.cpp
           LIBS drlab_verify drlab_generators)

# plots/mesh.py: what it draws, checked from its --summary-json and the PNG's pixels
# (stdlib unittest on Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy).
add_test(NAME plots.mesh COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_mesh_plot.py -v)
# README.md's quick start, every command as written (tests/docs/test_quickstart.py).
add_test(NAME docs.quickstart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_quickstart.py -v)
set_tests_properties(docs.quickstart PROPERTIES COST 300
  ENVIRONMENT "DRLAB=$<TARGET_FILE:drlab>;DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 1500)
# plots/suite_plot.py: a metric against an option, on a hand-made summary.json.
add_test(NAME plots.suite COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_suite_plot.py -v)
set_tests_properties(plots.suite PROPERTIES ENVIRONMENT "DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}" TIMEOUT 300)
# plots/figure_*.py: the thesis figures drawn from a frozen figures.json, their content read back.
add_test(NAME plots.thesis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_thesis_plots.py -v)
set_tests_properties(plots.thesis PROPERTIES COST 100 TIMEOUT 300)
set_tests_properties(plots.mesh PROPERTIES COST 100
  ENVIRONMENT "DRLAB=$<TARGET_FILE:drlab>;DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 300)

# experiments/coverage.py: the coverage table of the theorem checks, on hand-made reports.
add_test(NAME experiments.coverage COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_coverage.py -v)
set_tests_properties(experiments.coverage PROPERTIES
  ENVIRONMENT "DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}" TIMEOUT 120)

# experiments/thesis.py: the thesis suite's figure data and claims table, on hand-made suite
# directories and on a real run of the quick thesis suite (about 25 s of cases in the normal
# build, ten times that under ASan+UBSan: hence the bound).
add_test(NAME experiments.thesis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_thesis.py -v)
set_tests_properties(experiments.thesis PROPERTIES COST 600
  ENVIRONMENT "DRLAB=$<TARGET_FILE:drlab>;DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 1500)

# experiments/tightness.py (issue 23): the tightness table, its figure and its claims, on a hand-made
# suite directory and a stand-in for drlab search.
add_test(NAME experiments.tightness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_tightness.py -v)
set_tests_properties(experiments.tightness PROPERTIES ENVIRONMENT "DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}" TIMEOUT 120)

# experiments/events_table.py: the main job's per-engine table of the per-event checks, against
# the verify reports of real runs (stdlib unittest on Debian's /usr/bin/python3).
add_test(NAME experiments.events_table COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_events_table.py -v)
set_tests_properties(experiments.events_table PROPERTIES COST 300
  ENVIRONMENT "DRLAB=$<TARGET_FILE:drlab>;DRLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 300)

# drlab search (issue 23): the optimisers on functions with known optima, the configuration's
# errors, and searches whose evaluations are suite cases of the drlab binary.
file(GLOB search_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/search/*.cpp)
drlab_test(test_search SOURCES ${search_sources} LIBS drlab_search COST 100)
add_dependencies(test_search drlab)
if(TARGET drlab-suite-mpi)
  add_dependencies(test_search drlab-suite-mpi)
  target_compile_definitions(test_search PRIVATE DRLAB_SUITE_MPI="$<TARGET_FILE:drlab-suite-mpi>")
else()
  target_compile_definitions(test_search PRIVATE DRLAB_SUITE_MPI="")
endif()
