find_package(GTest REQUIRED)
include(GoogleTest)

# A GoogleTest executable over the solver library, its tests discovered under one label.
function(rheo_test_executable name label timeout)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rheo_core GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${RHEO_WARNINGS} ${RHEO_MATH})
  target_compile_definitions(${name} PRIVATE RHEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} DISCOVERY_TIMEOUT 60)
endfunction()

# Fast tests of formulas and engine pieces: `ctest -L unit`.
rheo_test_executable(unit_tests unit 300
  unit/test_kernels.cpp
  unit/test_materials.cpp
  unit/test_neighbors.cpp
  unit/test_scene.cpp
  unit/test_scene_fuzz.cpp
  unit/test_engine.cpp
  unit/test_output.cpp
  unit/test_thermal.cpp
  unit/test_solids.cpp
  unit/test_registry.cpp
  unit/test_comm.cpp
  unit/test_fast_paths.cpp
  unit/test_surface_tension.cpp
  unit/test_oxide_skin.cpp
)

# Physics against exact solutions and experiments (VALIDATION.md): `ctest -L validation`.
rheo_test_executable(validation_tests validation 900
  validation/test_fluid_validation.cpp
  validation/test_thermal_validation.cpp
  validation/test_surface_heat.cpp
  validation/test_surface_tension.cpp
  validation/test_oxide_skin.cpp
  validation/test_buoyancy.cpp
  validation/test_gallium.cpp
  validation/test_ice_water.cpp
  validation/test_solid_scenes.cpp
  validation/test_dam_break_front.cpp
)

# Long forms of the validation (`ctest -L validation_long`, about 45 minutes on 2 cores): the
# cavity at Ra = 1e5 on a ladder of three resolutions and at Ra = 1e6, gallium melting at 42
# across, the settled static drop of radius 40 (surface tension). The Ra = 1e6 case does not
# pass yet (80 across: Nu -8 %, u_max -10 %, v_max -8 %).
rheo_test_executable(long_validation_tests validation_long 7200 validation/test_buoyancy.cpp validation/test_gallium.cpp
                     validation/test_surface_tension.cpp validation/test_dam_break_front.cpp)
target_compile_definitions(long_validation_tests PRIVATE RHEO_VALIDATION_LONG=1)


set(RHEO_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with numpy, matplotlib, vtk and yaml for the postprocessing tests")

# The command-line program end to end: exit codes and files.
add_test(NAME cli.check_every_config
         COMMAND ${CMAKE_COMMAND} -DRHEO=$<TARGET_FILE:rheo> -DCONFIGS=${PROJECT_SOURCE_DIR}/configs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_configs.cmake)
set_tests_properties(cli.check_every_config PROPERTIES LABELS unit)
add_test(NAME cli.bad_input_exit_code
         COMMAND ${CMAKE_COMMAND} -DRHEO=$<TARGET_FILE:rheo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
set_tests_properties(cli.bad_input_exit_code PROPERTIES LABELS unit)
# The corpus of malformed scenes (inputs/bad/README.md): exact messages, exit code 2, no output.
add_test(NAME cli.bad_input_corpus
         COMMAND ${CMAKE_COMMAND} -DRHEO=$<TARGET_FILE:rheo> -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/inputs/bad
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_corpus
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_corpus.cmake)
set_tests_properties(cli.bad_input_corpus PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME cli.numerical_failure_exit_code
         COMMAND ${CMAKE_COMMAND} -DRHEO=$<TARGET_FILE:rheo> -DCONFIGS=${PROJECT_SOURCE_DIR}/configs
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_blowup
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/blowup.cmake)
set_tests_properties(cli.numerical_failure_exit_code PROPERTIES LABELS unit)

# The code's structure: the folders include each other in one direction only and the engine
# names no effect (tests/code/layers.py); configs/README.md's effect tables are those the
# declarations print (tests/code/effect_docs.py; `--write` regenerates them).
add_test(NAME code.layers COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/code/layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(code.layers PROPERTIES LABELS unit)
add_test(NAME code.effect_docs
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/code/effect_docs.py $<TARGET_FILE:rheo>
                 ${PROJECT_SOURCE_DIR}/configs/README.md)
set_tests_properties(code.effect_docs PROPERTIES LABELS unit)
# No function over 80 lines in solver/, physics/ and io/ without a `// long:` reason above it.
add_test(NAME code.function_lengths
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/code/function_lengths.py ${PROJECT_SOURCE_DIR} --check)
set_tests_properties(code.function_lengths PROPERTIES LABELS unit)

# ParaView (pvbatch, unpacked privately by scripts/paraview.sh) renders a run's frames.
add_test(NAME paraview.render_dam_break
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/paraview_render.sh $<TARGET_FILE:rheo>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_render)
set_tests_properties(paraview.render_dam_break PROPERTIES LABELS paraview SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.user_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/user_input.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_user_input)
set_tests_properties(cli.user_input PROPERTIES LABELS unit TIMEOUT 120)
# Every scene in configs/ (and subfolders): a short run round-trips through its resolved scene,
# restarts on another thread count bit-identically, and sweeps (tests/cli/round_trip.py). The
# long form runs every scene as shipped to its end: `ctest -L scenes_long`.
add_test(NAME cli.round_trip
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/round_trip.py $<TARGET_FILE:rheo>
                 ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/cli_round_trip)
set_tests_properties(cli.round_trip PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 1500)
add_test(NAME cli.every_scene_to_its_end
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/round_trip.py $<TARGET_FILE:rheo>
                 ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/cli_every_scene --long)
set_tests_properties(cli.every_scene_to_its_end PROPERTIES LABELS scenes_long SKIP_RETURN_CODE 77 TIMEOUT 14400)
add_test(NAME cli.checkpoint_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_restart)
set_tests_properties(cli.checkpoint_restart PROPERTIES LABELS unit TIMEOUT 300)
# A full disk during a frame and a checkpoint write, a death inside a frame write, and the
# folder lock (a second run or restart into a live run's folder is refused), about 10 s.
add_test(NAME cli.write_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_faults.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_write_faults)
set_tests_properties(cli.write_faults PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
# kill -9 at random moments (seeded) and --restart until the run finishes, byte-identical to an
# uninterrupted run: 6 kill -9 (plus deaths inside a frame write by a test hook) in the default
# run, about 10 s; 40 under label kill_long, about 1.5 min.
add_test(NAME cli.kill_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_restart.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_kill_restart 6 3)
set_tests_properties(cli.kill_restart PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME cli.kill_restart_long
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_restart.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_kill_restart_long 40 7)
set_tests_properties(cli.kill_restart_long PROPERTIES LABELS kill_long TIMEOUT 1800)

# The postprocessing scripts (postprocess/*.py) on a Stefan and a short melt run, about 30 s.
# Skipped (77) when this Python lacks numpy, matplotlib, vtk or yaml.
add_test(NAME postprocess.scripts
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/postprocess/test_postprocess.py
                 $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/postprocess)
set_tests_properties(postprocess.scripts PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
# One render_frames.py call renders a melt run by temperature and by phase (categorical legend).
add_test(NAME paraview.render_melt_temperature_phase
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postprocess/paraview_render_thermal.sh
                 $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_thermal)
set_tests_properties(paraview.render_melt_temperature_phase PROPERTIES
                     LABELS paraview SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep.sh $<TARGET_FILE:rheo> ${PROJECT_SOURCE_DIR}/configs
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep)
set_tests_properties(cli.sweep PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME cli.hdf5_frames
         COMMAND ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/hdf5_frames.py $<TARGET_FILE:rheo>
                 ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/cli_hdf5)
set_tests_properties(cli.hdf5_frames PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
# The accuracy-cost study script in its quick form on one problem (the full study is
# `/usr/bin/python3 postprocess/accuracy_cost.py`, docs/accuracy-cost.md).
add_test(NAME postprocess.accuracy_cost_quick
         COMMAND ${RHEO_PYTHON} ${PROJECT_SOURCE_DIR}/postprocess/accuracy_cost.py --quick --only stefan
                 --rheo $<TARGET_FILE:rheo> --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_cost
                 --docs-dir ${CMAKE_CURRENT_BINARY_DIR}/accuracy_cost/docs)
set_tests_properties(postprocess.accuracy_cost_quick PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "wrote .*accuracy-cost.md")
# rheo against PySPH (postprocess/pysph_compare.py) in its quick form, about 1 min: label
# `benchmark`, not a correctness test. Skipped (77) when PySPH (python3-pysph) cannot be imported.
add_test(NAME benchmark.pysph_compare_quick
         COMMAND ${RHEO_PYTHON} ${PROJECT_SOURCE_DIR}/postprocess/pysph_compare.py --quick
                 --rheo $<TARGET_FILE:rheo> --out ${CMAKE_CURRENT_BINARY_DIR}/pysph_compare
                 --json ${CMAKE_CURRENT_BINARY_DIR}/pysph_compare/quick.json)
set_tests_properties(benchmark.pysph_compare_quick PROPERTIES LABELS benchmark SKIP_RETURN_CODE 77 TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "wrote .*quick.json" FAIL_REGULAR_EXPRESSION "FAILED")

# The hard-cases suite (tests/stability/README.md). Short form: label `stability`, part of the
# default run (scripts/test.sh). Long form: the same tests with RHEO_STABILITY_LONG=1 (ten times
# the steps), label `stability_long`, left out of scripts/test.sh: `ctest -L stability_long`.
rheo_test_executable(stability_tests stability 900 stability/test_stability.cpp)
gtest_discover_tests(stability_tests TEST_SUFFIX .long
                     PROPERTIES LABELS stability_long TIMEOUT 7200 ENVIRONMENT RHEO_STABILITY_LONG=1
                     DISCOVERY_TIMEOUT 60)

# Google Benchmark of the neighbour build and of each stage (tests/benchmarks, docs/performance.md).
# Not a test: run by postprocess/benchmark.py (scripts/benchmark.sh) or by hand.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(rheo_bench benchmarks/bench_stages.cpp)
  target_link_libraries(rheo_bench PRIVATE rheo_core benchmark::benchmark)
  target_compile_options(rheo_bench PRIVATE ${RHEO_WARNINGS} ${RHEO_MATH})
  target_compile_definitions(rheo_bench PRIVATE RHEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(benchmark_FOUND)
  # The benchmark driver end to end at small sizes (a smoke test of the report, not a timing test).
  add_test(NAME postprocess.benchmark_quick
           COMMAND ${RHEO_PYTHON} ${PROJECT_SOURCE_DIR}/postprocess/benchmark.py --quick --only reference,stages
                   --rheo $<TARGET_FILE:rheo> --bench $<TARGET_FILE:rheo_bench>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/benchmark --docs ${CMAKE_CURRENT_BINARY_DIR}/benchmark/performance.md)
  set_tests_properties(postprocess.benchmark_quick PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "wrote .*performance.md")
endif()

# The structural fuzzer over the scene reader and the command line (tests/fuzz/README.md).
# Short form: a fixed 600 cases (about a minute on 2 cores), label `fuzz`, in the default run.
# Long form: 100 000 cases of another seed, label `fuzz_long`, left out of scripts/test.sh.
set(RHEO_FUZZ ${RHEO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_scenes.py --rheo $<TARGET_FILE:rheo>
              --root ${PROJECT_SOURCE_DIR} --jobs 2)
if(RHEO_SANITIZE)
  # ASan reserves terabytes of address space, so RLIMIT_AS cannot bound it: its own
  # hard_rss_limit_mb (ASAN_OPTIONS below) bounds the memory instead.
  list(APPEND RHEO_FUZZ --memory-gb 0)
endif()
add_test(NAME fuzz.short COMMAND ${RHEO_FUZZ} --seed 1 --cases 600 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_short)
set_tests_properties(fuzz.short PROPERTIES LABELS fuzz TIMEOUT 900)
add_test(NAME fuzz.long COMMAND ${RHEO_FUZZ} --seed 2 --cases 100000 --show 50
                                --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_long)
set_tests_properties(fuzz.long PROPERTIES LABELS fuzz_long TIMEOUT 36000)

# With -DRHEO_SANITIZE=ON (a separate build folder, CMakeLists.txt), label `sanitize`: the unit
# tests, the bad-input corpus, the short fuzzer and the round trip over every scene, with any
# AddressSanitizer, LeakSanitizer or UndefinedBehaviorSanitizer report failing the test.
if(RHEO_SANITIZE)
  set(RHEO_SANITIZER_ENV
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1:hard_rss_limit_mb=6144:detect_stack_use_after_return=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitize/lsan.supp:print_suppressions=0")
  add_test(NAME sanitize.unit_tests COMMAND unit_tests)
  set_tests_properties(sanitize.unit_tests PROPERTIES LABELS sanitize TIMEOUT 1800)
  set(sanitized sanitize.unit_tests fuzz.short cli.bad_input_corpus)
  if(TEST cli.round_trip)
    list(APPEND sanitized cli.round_trip)
  endif()
  foreach(t ${sanitized})
    set_property(TEST ${t} APPEND PROPERTY LABELS sanitize)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT ${RHEO_SANITIZER_ENV})
  endforeach()
  set_property(TEST cli.bad_input_corpus PROPERTY TIMEOUT 900)
  if(TEST cli.round_trip)
    set_property(TEST cli.round_trip PROPERTY TIMEOUT 7200)  # the sanitizers slow rheo 3-5 times
  endif()
endif()

# Several ranks (label mpi): an MPI build's rheo (cmake -DRHEO_WITH_MPI=ON, scripts/setup_mpi.sh)
# against this build's. scripts/test.sh builds it and passes its path; without it these tests
# are not defined.
set(RHEO_MPI_RHEO "" CACHE FILEPATH "rheo of an MPI build, for the tests labelled mpi")
if(RHEO_MPI_RHEO)
  # thermo.csv and every frame identical to the serial build on 1-4 ranks x 1-2 threads, six
  # scenes (tests/mpi/same_as_serial.sh), about 4 minutes on 2 cores.
  add_test(NAME mpi.same_as_serial
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_as_serial.sh $<TARGET_FILE:rheo> ${RHEO_MPI_RHEO}
                   ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/mpi_same)
  # Restarts 4 -> 2 -> 1 and 1 -> 3 ranks identical to an uninterrupted run, about 1 minute.
  add_test(NAME mpi.restart_ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart_ranks.sh $<TARGET_FILE:rheo> ${RHEO_MPI_RHEO}
                   ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/mpi_restart)
  # An input error and a numerical failure on 2 ranks: the serial exit code and message.
  add_test(NAME mpi.failures
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/failures.sh $<TARGET_FILE:rheo> ${RHEO_MPI_RHEO}
                   ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/mpi_failures)
  # rheo sweep --emit slurm --ranks 2: array tasks started with srun (here an srun on mpirun).
  add_test(NAME mpi.slurm_sweep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/slurm_sweep.sh $<TARGET_FILE:rheo> ${RHEO_MPI_RHEO}
                   ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/mpi_slurm)
  # output.vtu_pieces: per_rank on 3 ranks: pieces hold the serial frames; pvbatch renders the run.
  add_test(NAME mpi.pvtu_render
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/pvtu_render.sh $<TARGET_FILE:rheo> ${RHEO_MPI_RHEO}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_pvtu)
  set_tests_properties(mpi.pvtu_render PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(mpi.same_as_serial mpi.restart_ranks mpi.failures mpi.slurm_sweep mpi.pvtu_render PROPERTIES
                       LABELS mpi TIMEOUT 1800)
endif()
