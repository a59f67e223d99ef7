# GoogleTest suites: unit/ (one component), verification/ (analytic and
# published answers), regression/ (whole runs). Each solver keeps its own list
# in tests/<solver>_tests.cmake, included below when present.
include(GoogleTest)

# cs_add_gtest(NAME SOURCES ... LIBS ... [LABELS kind]). One label per test,
# its kind (unit, verification, regression): gtest_discover_tests() writes a
# label list into set_tests_properties() unquoted, so a second label would be
# lost. Select a solver's tests by name: ctest -R Sph, ctest -R Fem.
function(cs_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} cs_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CS_VERIFICATION_DIR="${CMAKE_CURRENT_BINARY_DIR}/verification")
  list(LENGTH ARG_LABELS n_labels)
  if(n_labels GREATER 1)
    message(FATAL_ERROR "cs_add_gtest(${name}): one label only (got ${ARG_LABELS})")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

cs_add_gtest(test_materials
  SOURCES unit/test_johnson_cook.cpp unit/test_radial_return.cpp unit/test_mie_gruneisen.cpp
          unit/test_objectivity.cpp unit/test_damage.cpp unit/test_cohesive_law.cpp
          unit/test_material_library.cpp
  LIBS cs_common LABELS unit)
cs_add_gtest(test_decks
  SOURCES unit/test_deck_parsing.cpp unit/test_quantities.cpp unit/test_result_record.cpp
          unit/test_checkpoint.cpp
  LIBS cs_common LABELS unit)

cs_add_gtest(test_impact_outcome
  SOURCES unit/test_impact_outcome.cpp unit/test_absorbing_layer.cpp unit/test_energy_guard.cpp
          unit/test_balanced_split.cpp unit/test_run_validity.cpp
  LIBS cs_common LABELS unit)

cs_add_gtest(test_harness
  SOURCES unit/test_compare.cpp unit/test_run_guards.cpp unit/test_output_dirs.cpp
  LIBS cs_harness LABELS unit)

if(TARGET cs_sph)
  cs_add_gtest(test_sweep SOURCES regression/test_sweep.cpp LIBS cs_harness LABELS regression)
  # Two MPI ranks share a two-run sweep; each run is written by one rank only.
  set(sweep_mpi_dir ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi)
  add_test(NAME csbench.sweep_mpi_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${sweep_mpi_dir})
  set_tests_properties(csbench.sweep_mpi_clean PROPERTIES FIXTURES_SETUP sweep_mpi)
  add_test(NAME csbench.sweep_mpi_two_ranks
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
            $<TARGET_FILE:csbench> sweep ${PROJECT_SOURCE_DIR}/benchmarks/cases/al_on_al_seed.toml
            --velocities 600,800 --threads 1 --out ${sweep_mpi_dir}
            --set simulation.resolution=8 --set "simulation.end_time=60 ns"
            --set "substrate.width=75 um" --set "substrate.depth=50 um" --set output.frames=0)
  set_tests_properties(csbench.sweep_mpi_two_ranks PROPERTIES
    FIXTURES_REQUIRED sweep_mpi LABELS regression
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    PASS_REGULAR_EXPRESSION "2 runs \\(2 run now, 0 already complete, 0 failed\\)")
  # A full disk and a locked --out: clean failed records, one-line errors.
  add_test(NAME csbench.faults
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_test.sh $<TARGET_FILE:csbench>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/faults)
  set_tests_properties(csbench.faults PROPERTIES LABELS regression ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # Output directories, checkpoints and records read back, bounds, special
  # files: one reproducer per class, each a one-line refusal that touches nothing.
  add_test(NAME csbench.integrity
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/integrity_test.sh $<TARGET_FILE:csbench>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/integrity)
  set_tests_properties(csbench.integrity PROPERTIES LABELS regression ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # A short run of the checkpoint and record fuzzer (scripts/sanitize.sh runs
  # it for ten minutes under ASan): no crash, hang or silently other result.
  add_test(NAME csbench.fuzz_records
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_records.py --csbench $<TARGET_FILE:csbench>
            --trials 24 --seed 1 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_records)
  set_tests_properties(csbench.fuzz_records PROPERTIES LABELS regression ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()

# Per method, on the seed deck with the small substrate of the MPI sweep test:
#  - kill and restart: a run SIGKILLed after a checkpoint and
#    continued with --restart, and a killed sweep point run again, end bitwise
#    as the same run left alone (summary, series, frames); cohesion on, so that
#    bonds and their history are part of the state;
#  - `csbench measure`: the outcome layer's metrics at every frame of a run;
#    the last frame's are the record's.
set(small_substrate --set "substrate.width=75 um" --set "substrate.depth=50 um")
foreach(method sph fem)
  if(TARGET cs_${method})
    set(common_args --csbench $<TARGET_FILE:csbench> --method ${method}
                    --deck ${PROJECT_SOURCE_DIR}/benchmarks/cases/al_on_al_seed.toml ${small_substrate})
    add_test(NAME csbench.restart_${method}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart_test.py ${common_args}
              --velocity 700 --resolution 8 --cohesion on --every "6 ns"
              --set "simulation.end_time=80 ns" --set output.frames=21
              --work ${CMAKE_CURRENT_BINARY_DIR}/restart_${method})
    set_tests_properties(csbench.restart_${method} PROPERTIES LABELS regression
      ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
    if(method STREQUAL "sph")
      # The segment backstop's candidate lists are state too (soft pairs, so
      # that it acts: SphSeedImpact.SegmentContactBitwiseIdenticalForOneAndTwoThreads).
      add_test(NAME csbench.restart_sph_segment_contact
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart_test.py ${common_args}
                --velocity 700 --resolution 8 --cohesion on --every "6 ns"
                --set "simulation.end_time=80 ns" --set output.frames=21
                --set sph.segment_contact=true --set sph.contact_stiffness=0.05
                --work ${CMAKE_CURRENT_BINARY_DIR}/restart_sph_segment_contact)
      set_tests_properties(csbench.restart_sph_segment_contact PROPERTIES LABELS regression
        ENVIRONMENT "OMP_WAIT_POLICY=passive;OMP_NUM_THREADS=2")
    endif()
    add_test(NAME csbench.measure_${method}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/measure_test.py ${common_args}
              --set "simulation.end_time=40 ns" --set output.frames=5
              --work ${CMAKE_CURRENT_BINARY_DIR}/measure_${method})
    set_tests_properties(csbench.measure_${method} PROPERTIES LABELS regression
      ENVIRONMENT "OMP_WAIT_POLICY=passive")
  endif()
endforeach()

foreach(solver sph fem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}_tests.cmake AND TARGET cs_${solver})
    include(${CMAKE_CURRENT_SOURCE_DIR}/${solver}_tests.cmake)
  endif()
endforeach()

# Both solvers through the one outcome layer (common/include/cs/impact/).
if(TARGET cs_sph AND TARGET cs_fem)
  cs_add_gtest(test_outcome_regression
    SOURCES regression/outcome_regression_test.cpp
    LIBS cs_sph cs_fem LABELS regression)
  target_compile_options(test_outcome_regression PRIVATE -Wno-missing-braces)
endif()

# The command-line front end, end to end.
# A material defined in the deck runs in both methods, and summary.json's copy
# of it reruns the case bit for bit.
if(TARGET cs_sph AND TARGET cs_fem)
  add_test(NAME csbench.user_material
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/user_material_test.py
            --csbench $<TARGET_FILE:csbench>
            --deck ${PROJECT_SOURCE_DIR}/benchmarks/cases/user_material_steel.toml
            --work ${CMAKE_CURRENT_BINARY_DIR}/user_material)
  set_tests_properties(csbench.user_material PROPERTIES LABELS regression
    ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()

# A Python unit test of the analysis package (tests/unit/<module>.py), label
# unit. It runs from the source root, where benchmarks.analysis and
# tests.unit import as packages.
function(cs_add_python_unit_test name module)
  add_test(NAME ${name} COMMAND /usr/bin/python3 -m unittest tests.unit.${module}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

# The Richardson extrapolation of the convergence step (benchmarks/analysis/derived.py).
cs_add_python_unit_test(SweepFigures.Richardson test_sweep_figures)

add_test(NAME csbench.check_seed_deck
  COMMAND csbench check ${PROJECT_SOURCE_DIR}/benchmarks/cases/al_on_al_seed.toml)
# Every deck of the bad-deck corpus is refused with the exact line it states.
add_test(NAME csbench.bad_deck_corpus
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_decks.py --csbench $<TARGET_FILE:csbench>)
set_tests_properties(csbench.bad_deck_corpus PROPERTIES LABELS unit)
# Mutation fuzzing of `csbench check`: 60 seeded cases, no crash, hang or
# unlocated rejection (the 10-minute run: results/README.md, "Deck fuzzing").
add_test(NAME csbench.deck_fuzz
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_decks.py --csbench $<TARGET_FILE:csbench> --seed 1 --cases 60)
set_tests_properties(csbench.deck_fuzz PROPERTIES LABELS unit)
add_test(NAME csbench.hugoniot_seed
  COMMAND csbench hugoniot --material aluminium-seed --velocity 780)
set_tests_properties(csbench.hugoniot_seed PROPERTIES PASS_REGULAR_EXPRESSION "pressure +P +6\\.24[0-9] GPa")
# The traction-threshold bisection (benchmarks/analysis/traction_threshold.py) and its report.
cs_add_python_unit_test(TractionThreshold.Bisection test_traction_threshold)
# The agreement table of SPH against FEM (benchmarks/analysis/agreement_table.py).
cs_add_python_unit_test(AgreementTable.OrderDifferenceAndLostCrater test_agreement_table)
# The crater study's geometry (benchmarks/analysis/crater_study.py).
cs_add_python_unit_test(CraterStudy.VolumesAndProfile test_crater_study)
# The FEM interpenetration count (benchmarks/analysis/fem_interpenetration.py).
cs_add_python_unit_test(FemInterpenetration.DeepNodesAndFolds test_fem_interpenetration)
# How thin the FEM's interface elements get (benchmarks/analysis/fem_interface_sheets.py).
cs_add_python_unit_test(FemInterfaceSheets.ThicknessAndPinnedSheets test_fem_interface_sheets)
# A contact time's tail of a few lingering pairs.
cs_add_python_unit_test(ContactTail.BulkAndTail test_contact_tail)
