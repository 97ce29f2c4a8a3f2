odeval_test(studies_tests
  SOURCES fit_test.cpp drift_test.cpp table_test.cpp study_test.cpp gate_file_test.cpp stiff_stability_test.cpp xpbd_stability_test.cpp
          reference_cache_test.cpp interrupt_test.cpp memory_estimate_test.cpp plugin_integrator_test.cpp
          advice_test.cpp parallel_test.cpp problem_reference_test.cpp publication_test.cpp run_record_test.cpp
          merge_test.cpp extended_reference_test.cpp measured_reference_test.cpp stability_islands_test.cpp
          advice_stability_test.cpp cost_test.cpp verdict_codes_test.cpp convergence_precision_test.cpp
          advice_precision_test.cpp drift_precision_test.cpp stability_precision_test.cpp
  LIBS odeval::studies
  LABELS unit)

# Scenes the unit tests read.
target_compile_definitions(studies_tests PRIVATE ODEVAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The test plugins, and where plugin_integrator_test finds them.
add_subdirectory(plugins)
foreach(plugin leapfrog jacobian_probe failing_step nan_step no_symbol abi_version_99 no_step frozen_clock)
  string(TOUPPER ${plugin} _upper)
  target_compile_definitions(studies_tests PRIVATE ODEVAL_TEST_PLUGIN_${_upper}="$<TARGET_FILE:test_plugin_${plugin}>")
  add_dependencies(studies_tests test_plugin_${plugin})
endforeach()

# The tests solve their references (--no-cache) and leave the user's cache alone,
# except cli.reference_cache.*, which use a cache folder of their own.

# Bad command lines: a clear message naming the input, exit code 2, nothing written.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
function(odeval_cli_failure name code regex)
  add_test(NAME cli.${name} COMMAND ${_expect} ${code} ${regex} ${_out}/${name} -- $<TARGET_FILE:odeval> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
odeval_cli_failure(unknown_problem 2 "unknown problem 'sprng'.*spring" convergence --problem sprng --out ${_out}/unknown_problem)
odeval_cli_failure(unknown_integrator 2 "unknown integrator 'leapfrog'.*expected one of: explicit-euler" convergence -p spring -i leapfrog --out ${_out}/unknown_integrator)
odeval_cli_failure(bad_integrator_parameter 2 "integrator 'xpbd:substep=8': unknown parameter 'substep'.*xpbd takes substeps [(]default 1[)], iterations [(]default 10[)]" convergence -p spring -i xpbd:substep=8 --out ${_out}/bad_integrator_parameter)
odeval_cli_failure(integrator_takes_no_parameters 2 "integrator 'rk4:substeps=2': rk4 takes no parameters" convergence -p spring -i rk4:substeps=2 --out ${_out}/integrator_takes_no_parameters)
odeval_cli_failure(negative_dt 2 "--dt: expected a finite value > 0, got -0.1" convergence -p spring --dt -0.1 --out ${_out}/negative_dt)
odeval_cli_failure(nan_dt 2 "--dt: expected a finite value > 0" convergence -p spring --dt nan --out ${_out}/nan_dt)
odeval_cli_failure(dt_above_span 2 "longer than the time span" convergence -p spring --dt 1000 --out ${_out}/dt_above_span)
odeval_cli_failure(levels_below_two 2 "--levels: expected at least 2, got 1" convergence -p spring --dt-max 0.1 --levels 1 --out ${_out}/levels_below_two)
odeval_cli_failure(unwritable_out 4 "output folder /proc/odeval-test: cannot create it [(]No such file or directory[)]" convergence -p spring --no-cache --out /proc/odeval-test)
odeval_cli_failure(bad_shard 2 "--shard: expected K/N" convergence -p spring --shard 3/2 --out ${_out}/bad_shard)
odeval_cli_failure(drift_bad_periods 2 "--periods: expected a finite value > 0" drift -p spring --periods -3 --out ${_out}/drift_bad_periods)
odeval_cli_failure(run_needs_one_problem 2 "expected exactly one --problem or --scene" run -i rk4 --dt 0.1 --out ${_out}/run_needs_one_problem/t.csv)
odeval_cli_failure(missing_scene 2 "no-such-scene.json" run --scene ${_out}/no-such-scene.json -i rk4 --dt 0.1 --out ${_out}/missing_scene/t.csv)
odeval_cli_failure(gate_bad_file 2 "bad-gates.json: /gates/0/metric: unknown metric 'ordr'.*did you mean 'order'" gate --gates ${CMAKE_CURRENT_SOURCE_DIR}/bad-gates.json --junit ${_out}/gate_bad_file/gates.xml)
odeval_cli_failure(unwritable_cache_dir 2 "--cache-dir /proc/odeval-cache: cannot create it" convergence -p spring --cache-dir /proc/odeval-cache --out ${_out}/unwritable_cache_dir)
odeval_cli_failure(bad_cvode_vector 2 "--cvode-vector: serial not in" convergence -p kepler-eccentric --cvode-vector serial --out ${_out}/bad_cvode_vector)
odeval_cli_failure(span_not_a_multiple 2 "--t-end: the span 5 is not a multiple of spring's output interval" convergence -p spring --t-end 5 --out ${_out}/span_not_a_multiple)
# An option given is never taken for its default: 0 is refused like any value out of range.
odeval_cli_failure(convergence_zero_dt 2 "--dt: expected a finite value > 0, got 0$" convergence -p spring --dt 0 --no-cache --out ${_out}/convergence_zero_dt)
odeval_cli_failure(convergence_zero_dt_max 2 "--dt-max: expected a finite value > 0" convergence -p spring --dt-max 0 --no-cache --out ${_out}/convergence_zero_dt_max)
odeval_cli_failure(convergence_zero_levels 2 "--levels: expected at least 2, got 0" convergence -p spring --dt-max 0.1 --levels 0 --no-cache --out ${_out}/convergence_zero_levels)
odeval_cli_failure(convergence_zero_t_end 2 "--t-end: expected a time after t0" convergence -p spring --t-end 0 --no-cache --out ${_out}/convergence_zero_t_end)
odeval_cli_failure(convergence_bad_precision 2 "--precision: single not in [{]double, ?float, ?both[}]" convergence -p spring --precision single --no-cache --out ${_out}/convergence_bad_precision)
odeval_cli_failure(convergence_float_implicit 2 "--precision: no float form of implicit-euler [(]only the explicit methods and xpbd exist in float" convergence -p spring -i rk4 -i implicit-euler --precision float --no-cache --out ${_out}/convergence_float_implicit)
odeval_cli_failure(convergence_both_plugin 2 "--precision: no float form of leapfrog " convergence -p spring --plugin $<TARGET_FILE:test_plugin_leapfrog> --precision both --no-cache --out ${_out}/convergence_both_plugin)
odeval_cli_failure(advise_float_implicit 2 "--precision: no float form of implicit-euler [(]only the explicit methods and xpbd exist in float" advise -p spring -i rk4 -i implicit-euler --target position=1e-3 --precision float --no-cache --out ${_out}/advise_float_implicit)
odeval_cli_failure(run_precision_both 2 "--precision both: run writes one trajectory. expected double or float" run -p spring -i rk4 --dt 0.1 --precision both --out ${_out}/run_precision_both/t.csv)
odeval_cli_failure(run_float_implicit 2 "--precision: no float form of implicit-euler" run -p spring -i implicit-euler --dt 0.1 --precision float --out ${_out}/run_float_implicit/t.csv)
odeval_cli_failure(run_float_reference 2 "--precision float: closed-form is a reference" run -p spring -i closed-form --dt 0.1 --precision float --out ${_out}/run_float_reference/t.csv)
odeval_cli_failure(stability_bad_precision 2 "--precision: single not in [{]double, ?float, ?both[}]" stability -p spring --precision single --out ${_out}/stability_bad_precision)
odeval_cli_failure(stability_float_implicit 2 "--precision: no float form of implicit-euler [(]only the explicit methods and xpbd exist in float" stability -p spring -i rk4 -i implicit-euler --precision float --out ${_out}/stability_float_implicit)
odeval_cli_failure(workprecision_both_implicit 2 "--precision: no float form of implicit-midpoint [(]only the explicit methods and xpbd exist in float" workprecision -p spring -i rk4 -i implicit-midpoint --precision both --no-cache --out ${_out}/workprecision_both_implicit)
odeval_cli_failure(drift_zero_dt 2 "--dt: expected a finite value > 0, got 0$" drift -p spring --dt 0 --no-cache --out ${_out}/drift_zero_dt)
odeval_cli_failure(drift_zero_periods 2 "--periods: expected a finite value > 0" drift -p spring --periods 0 --no-cache --out ${_out}/drift_zero_periods)
odeval_cli_failure(drift_zero_t_end 2 "--t-end: expected a finite value > 0" drift -p spring --t-end 0 --no-cache --out ${_out}/drift_zero_t_end)
odeval_cli_failure(drift_bad_precision 2 "--precision: single not in [{]double, ?float, ?both[}]" drift -p spring --precision single --no-cache --out ${_out}/drift_bad_precision)
odeval_cli_failure(drift_float_implicit 2 "--precision: no float form of implicit-euler [(]only the explicit methods and xpbd exist in float" drift -p spring -i rk4 -i implicit-euler --precision float --no-cache --out ${_out}/drift_float_implicit)
odeval_cli_failure(stability_zero_periods 2 "--periods: expected a finite value > 0" stability -p spring --periods 0 --out ${_out}/stability_zero_periods)
odeval_cli_failure(advise_zero_t_end 2 "--t-end: expected a time after t0" advise -p spring -i rk4 --target position=1e-3 --t-end 0 --no-cache --out ${_out}/advise_zero_t_end)
odeval_cli_failure(run_zero_t_end 2 "--t-end: expected a finite value > 0" run -p spring -i rk4 --dt 0.1 --t-end 0 --out ${_out}/run_zero_t_end/t.csv)
odeval_cli_failure(zero_jobs 2 "--jobs: expected at least 1, got 0" convergence -p spring --jobs 0 --no-cache --out ${_out}/zero_jobs)
odeval_cli_failure(gate_zero_jobs 2 "--jobs: expected at least 1, got 0" gate --jobs 0 --no-cache --junit ${_out}/gate_zero_jobs/gates.xml)
# Runs too large for the machine's memory: refused up front with the estimate.
odeval_cli_failure(memory_run_steps 2 "run: --dt 1e-15 [(].* steps[)] needs about [0-9.]+ EB [(]trajectory CSV, .* rows: .*[)], more than this machine's [0-9.]+ [GTM]B of memory" run -p spring -i rk4 --dt 1e-15 --out ${_out}/memory_run_steps/t.csv)
odeval_cli_failure(memory_study_size 2 "study: --size 1000 [(]cloth: 1000000 particles[)] needs about [0-9.]+ [GT]B [(].*trajectories table.*[)], more than this machine's 16.0 GB of memory" study --size 1000 --no-report --no-cache --out ${_out}/memory_study_size)
# ... on a machine of 16 GB, whatever this one has (the estimate is about 70 GB).
set_tests_properties(cli.memory_study_size PROPERTIES ENVIRONMENT ODEVAL_MEMORY_BYTES=16e9)
# (2^40 output intervals of the spring: a span convergence accepts.)
odeval_cli_failure(memory_convergence_span 2 "convergence: --t-end 9.46456e[+]11 needs about [0-9.]+ [TPE]B [(]spring: closed-form reference, .* states of 2 particles" convergence -p spring --t-end 946455636745.9926 --no-cache --out ${_out}/memory_convergence_span)
odeval_cli_failure(advise_needs_a_target 2 "--target is required" advise -p spring --out ${_out}/advise_needs_a_target)
odeval_cli_failure(advise_bad_target 2 "--target 'position=-1': '-1' is not a number > 0 [(]expected KIND=VALUE, KIND one of position, position-m, velocity, velocity-mps, energy" advise -p spring --target position=-1 --out ${_out}/advise_bad_target)
odeval_cli_failure(advise_unknown_kind 2 "--target 'positon=1e-3': unknown kind 'positon'" advise -p spring --target positon=1e-3 --out ${_out}/advise_unknown_kind)
odeval_cli_failure(advise_below_resolution 2 "--target position <= 1e-13 L: below what spring's reference resolves" advise -p spring -i rk4 --target position=1e-13 --no-cache --out ${_out}/advise_below_resolution)
odeval_cli_failure(gate_missing_file 2 "--gates: File does not exist" gate --gates ${_out}/no-such-gates.json --junit ${_out}/gate_missing_file/gates.xml)

# Every command answers --help.
foreach(cmd list export run crosscheck convergence drift stability workprecision advise study report merge gate)
  add_test(NAME cli.help.${cmd} COMMAND $<TARGET_FILE:odeval> ${cmd} --help)
  set_tests_properties(cli.help.${cmd} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "Usage")
endforeach()

# The reference cross-check must pass its bars on the closed-form problems.
add_test(NAME cli.crosscheck COMMAND $<TARGET_FILE:odeval> crosscheck -p spring -p spring-damped-under
         -p spring-damped-critical -p spring-damped-over -p free-fall -p projectile-drag -p kepler-eccentric
         -p kepler-circular --out ${_out}/crosscheck -q --no-cache)
set_tests_properties(cli.crosscheck PROPERTIES LABELS cli TIMEOUT 300)
# ... and with SUNDIALS' serial N_Vector under CVODE instead of odeval's.
add_test(NAME cli.crosscheck_serial_vector COMMAND $<TARGET_FILE:odeval> crosscheck -p kepler-eccentric -p spring-damped-under
         --cvode-vector sundials-serial --out ${_out}/crosscheck_serial_vector -q --no-cache)
set_tests_properties(cli.crosscheck_serial_vector PROPERTIES LABELS cli TIMEOUT 300)

# A small study whose outputs the report tests read (a fixture, not committed files).
set(ODEVAL_TEST_RESULTS ${CMAKE_BINARY_DIR}/test-results CACHE INTERNAL "")
add_test(NAME study.small COMMAND $<TARGET_FILE:odeval> study -p spring -p spring-damped-under -p kepler-eccentric
         -p cloth --size 6 --no-report -q --no-cache --out ${ODEVAL_TEST_RESULTS})
set_tests_properties(study.small PROPERTIES LABELS study FIXTURES_SETUP study_results TIMEOUT 600)

# The study's JSON validates against the committed schema.
if(ODEVAL_PYTHON)
  add_test(NAME study.schema
           COMMAND ${ODEVAL_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_schema.py)
  set_tests_properties(study.schema PROPERTIES
    LABELS study FIXTURES_REQUIRED study_results TIMEOUT 300
    ENVIRONMENT "ODEVAL_RESULTS_DIR=${ODEVAL_TEST_RESULTS};PYTHONDONTWRITEBYTECODE=1")
endif()


# The default accuracy gates (studies/gates/gates.json) pass on the built-in
# integrators and references; the verdicts also go to JUnit XML for CI.
add_test(NAME gates.default COMMAND $<TARGET_FILE:odeval> gate --no-cache --junit ${CMAKE_BINARY_DIR}/test-results/gates.xml)
set_tests_properties(gates.default PROPERTIES LABELS gates TIMEOUT 300)

# The study's choice for implicit methods on stiff problems, from the command line.
add_test(NAME cli.stability_implicit_frame_time_only
         COMMAND $<TARGET_FILE:odeval> stability -p spring-stiff-chain -i implicit-euler --implicit-frame-time-only
                 --format csv -q --out ${_out}/stability_implicit_frame_time_only)
set_tests_properties(cli.stability_implicit_frame_time_only PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "implicit-euler,double,[^,]*,not bisected,,,unconditionally stable [(]A-stable[)],1,true")

# The reference cache: the second of two identical runs with one --cache-dir
# solves no reference and writes the same tables.
set(_twice ${CMAKE_CURRENT_SOURCE_DIR}/reference_cache_twice.sh)
add_test(NAME cli.reference_cache.convergence
         COMMAND ${_twice} ${_out}/reference_cache_convergence convergence_fits --
                 $<TARGET_FILE:odeval> convergence -p spring -p kepler-eccentric -i velocity-verlet -i rk4)
add_test(NAME cli.reference_cache.study
         COMMAND ${_twice} ${_out}/reference_cache_study convergence_fits,drift_series,trajectories --
                 $<TARGET_FILE:odeval> study -p spring -p kepler-eccentric -i velocity-verlet --no-report)
set_tests_properties(cli.reference_cache.convergence cli.reference_cache.study PROPERTIES LABELS cli TIMEOUT 120)

# Reproducibility: the same tables, byte for byte (wall times aside), from two
# runs, from --jobs 1 and --jobs 2, and from two shards merged. Any Python 3
# will do (standard library only).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(_reproducible ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_tables.py)
set(_small_problems -p spring -p kepler-eccentric -p cloth --size 4)
add_test(NAME cli.reproducible.convergence COMMAND ${_reproducible} ${_out}/reproducible_convergence
         $<TARGET_FILE:odeval> convergence ${_small_problems} --no-cache)
add_test(NAME cli.reproducible.convergence_float COMMAND ${_reproducible} ${_out}/reproducible_convergence_float
         $<TARGET_FILE:odeval> convergence ${_small_problems} -i symplectic-euler -i rk4 -i xpbd --precision both
         --no-cache)
add_test(NAME cli.reproducible.drift COMMAND ${_reproducible} ${_out}/reproducible_drift
         $<TARGET_FILE:odeval> drift ${_small_problems} --no-cache)
add_test(NAME cli.reproducible.drift_float COMMAND ${_reproducible} ${_out}/reproducible_drift_float
         $<TARGET_FILE:odeval> drift ${_small_problems} -i symplectic-euler -i rk4 -i xpbd --precision both
         --no-cache)
add_test(NAME cli.reproducible.stability COMMAND ${_reproducible} ${_out}/reproducible_stability
         $<TARGET_FILE:odeval> stability ${_small_problems})
add_test(NAME cli.reproducible.stability_float COMMAND ${_reproducible} ${_out}/reproducible_stability_float
         $<TARGET_FILE:odeval> stability ${_small_problems} -i symplectic-euler -i rk4 -i xpbd --precision both)
set_tests_properties(cli.reproducible.convergence cli.reproducible.convergence_float cli.reproducible.drift
                     cli.reproducible.drift_float cli.reproducible.stability cli.reproducible.stability_float PROPERTIES
                     LABELS cli TIMEOUT 300 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

# A reference that fails (two bodies falling into each other: no solver passes
# their collision) is a row naming the solver's flag; the other problems' rows
# are measured and the command exits 3 (incomplete).
set(_incomplete ${CMAKE_CURRENT_SOURCE_DIR}/incomplete_study.sh)
set(_collision ${CMAKE_CURRENT_SOURCE_DIR}/data/head-on-collision.json)
add_test(NAME cli.reference_failure.extended
         COMMAND ${_incomplete} ${_out}/reference_failure_extended convergence
                 "rkf78-long-double failed with step_adjustment at t = 0.785" --
                 $<TARGET_FILE:odeval> convergence --scene ${_collision} -p spring -i velocity-verlet --no-cache -q)
add_test(NAME cli.reference_failure.gsl
         COMMAND ${_incomplete} ${_out}/reference_failure_gsl convergence "gsl-rk8pd failed with GSL_[A-Z]+ at t = 0.785" --
                 $<TARGET_FILE:odeval> convergence --scene ${_collision} -p spring -i velocity-verlet --reference gsl-rk8pd
                 --no-cache -q)
add_test(NAME cli.reference_failure.cvode
         COMMAND ${_incomplete} ${_out}/reference_failure_cvode convergence "cvode-adams failed with CV_[A-Z_]+ at t = 0.785" --
                 $<TARGET_FILE:odeval> convergence --scene ${_collision} -p spring -i velocity-verlet --reference cvode-adams
                 --no-cache -q)
add_test(NAME cli.reference_failure.study
         COMMAND ${_incomplete} ${_out}/reference_failure_study drift
                 "reference failed: rkf78-long-double failed with step_adjustment" --
                 $<TARGET_FILE:odeval> study --scene ${_collision} -p spring -i velocity-verlet --no-report --no-cache -q)
set_tests_properties(cli.reference_failure.extended cli.reference_failure.gsl cli.reference_failure.cvode
                     cli.reference_failure.study
                     PROPERTIES LABELS cli TIMEOUT 120)

# A dt that does not divide the span: the run says where its last step ends.
add_test(NAME cli.run_misses_its_end
         COMMAND $<TARGET_FILE:odeval> run -p spring -i velocity-verlet --dt 0.3 --t-end 1 --out ${_out}/run_misses_its_end.csv)
set_tests_properties(cli.run_misses_its_end PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "--dt 0.3 does not divide the span 1: the last of 3 steps ends at t = 0.9, 0.1 short of t = 1")

# Ctrl-C and SIGTERM during a study and during the report: stopped within a
# second, exit status 130 or 143, the message on stderr, no temporary file, no
# table of the unfinished run, an earlier run's tables untouched.
set(_interrupt ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_cli.py)
set(_interrupt_scenarios fresh earlier sigterm)
if(ODEVAL_PYTHON)
  list(APPEND _interrupt_scenarios report)
endif()
foreach(scenario ${_interrupt_scenarios})
  add_test(NAME cli.interrupt.${scenario}
           COMMAND ${_interrupt} $<TARGET_FILE:odeval> ${_out}/interrupt_${scenario} ${scenario})
  set_tests_properties(cli.interrupt.${scenario} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# A run that does not fit on its disk publishes nothing: on a small tmpfs (as
# root; skipped elsewhere, with the reason), exit status 4, the file and
# "No space left on device" on stderr, an earlier run's tables untouched.
add_test(NAME cli.full_disk COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_cli.py
         $<TARGET_FILE:odeval> ${_out}/full_disk)
set_tests_properties(cli.full_disk PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)

# Which run wrote each table: odeval merge refuses shards of two sweeps and an
# incomplete set; odeval report shows each table's run, warns of runs on
# different problems and refuses a folder a publication left half-replaced.
set(_runs_cli ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs_cli.py $<TARGET_FILE:odeval> ${_out}/runs)
if(ODEVAL_PYTHON)
  add_test(NAME cli.runs COMMAND ${_runs_cli} report)
else()
  add_test(NAME cli.runs COMMAND ${_runs_cli})
endif()
set_tests_properties(cli.runs PROPERTIES LABELS cli TIMEOUT 120)

# Plugins (studies/plugins/include/odeval/plugin.h). A library odeval cannot use is bad
# input: exit code 2, a message naming the file, nothing written.
odeval_cli_failure(plugin_missing_file 2 "no-such-plugin.so: cannot open shared object file"
                   convergence -p spring --plugin ${_out}/no-such-plugin.so --out ${_out}/plugin_missing_file)
odeval_cli_failure(plugin_no_symbol 2 "--plugin: .*no_symbol.so: no symbol odeval_plugin: not an odeval plugin"
                   drift -p spring --plugin $<TARGET_FILE:test_plugin_no_symbol> --out ${_out}/plugin_no_symbol)
odeval_cli_failure(plugin_abi_version 2 "abi_version_99.so: plugin ABI version 99, this odeval supports 1"
                   gate --plugin $<TARGET_FILE:test_plugin_abi_version_99> --junit ${_out}/plugin_abi_version/gates.xml)
odeval_cli_failure(plugin_no_step 2 "no_step.so: plugin 'stepless' has no step function"
                   stability -p spring --plugin $<TARGET_FILE:test_plugin_no_step> --out ${_out}/plugin_no_step)
odeval_cli_failure(plugin_twice 2 "both name their integrator 'leapfrog'"
                   convergence -p spring --plugin $<TARGET_FILE:test_plugin_leapfrog>
                   --plugin $<TARGET_FILE:test_plugin_euler_as_leapfrog> --out ${_out}/plugin_twice)

# Deliberately wrong schemes under the example plugins' names fail the
# examples' gates (exit 1), each on the gate its error breaks: explicit Euler
# claiming to be leapfrog has no bounded energy error, and the game loop that
# moves with the old velocity is explicit Euler again.
set(_gate_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_gate_failure.sh)
set(_plugin_gates ${PROJECT_SOURCE_DIR}/examples/plugins)
add_test(NAME gates.plugin.euler_fails_leapfrog_gates
         COMMAND ${_gate_failure} spring/leapfrog/drift_class --
                 $<TARGET_FILE:odeval> gate --no-cache --plugin $<TARGET_FILE:test_plugin_euler_as_leapfrog>
                 --gates ${_plugin_gates}/leapfrog.gates.json)
add_test(NAME gates.plugin.old_velocity_fails_game_loop_gates
         COMMAND ${_gate_failure} spring/game-loop/drift_class --
                 $<TARGET_FILE:odeval> gate --no-cache --plugin $<TARGET_FILE:test_plugin_game_loop_old_velocity>
                 --gates ${_plugin_gates}/game_loop.gates.json)
# ... and the default gates of a plugin, those of its claims: both claim to be
# symplectic (of order 1), and neither has the bounded energy error that
# brings: explicit Euler's grows without bound.
add_test(NAME gates.plugin.euler_fails_claimed_gates
         COMMAND ${_gate_failure} spring/leapfrog/drift_class --
                 $<TARGET_FILE:odeval> gate --no-cache --plugin $<TARGET_FILE:test_plugin_euler_as_leapfrog>)
add_test(NAME gates.plugin.old_velocity_fails_claimed_gates
         COMMAND ${_gate_failure} spring/game-loop/drift_class --
                 $<TARGET_FILE:odeval> gate --no-cache --plugin $<TARGET_FILE:test_plugin_game_loop_old_velocity>)
# A leapfrog whose second kick reads the force at t instead of t + h is
# leapfrog wherever forces do not depend on t: only the drive of
# spring-driven, whose order gate the claims bring, sees it.
add_test(NAME gates.plugin.frozen_clock_fails_the_driven_order
         COMMAND ${_gate_failure} spring-driven/frozen-clock/order --
                 $<TARGET_FILE:odeval> gate --no-cache --plugin $<TARGET_FILE:test_plugin_frozen_clock>
                 --only spring-driven/)
set_tests_properties(gates.plugin.euler_fails_leapfrog_gates gates.plugin.old_velocity_fails_game_loop_gates
                     gates.plugin.euler_fails_claimed_gates gates.plugin.old_velocity_fails_claimed_gates
                     gates.plugin.frozen_clock_fails_the_driven_order
                     PROPERTIES LABELS gates TIMEOUT 300)

# run takes one integrator: a built-in or a plugin. The leapfrog plugin's
# trajectory is velocity Verlet's, digit for digit (as the unit test shows).
odeval_cli_failure(run_integrator_and_plugin 2 "run: expected exactly one --integrator or --plugin"
                   run -p spring -i rk4 --plugin $<TARGET_FILE:test_plugin_leapfrog> --dt 0.1
                   --out ${_out}/run_integrator_and_plugin/t.csv)
add_test(NAME cli.run_plugin
         COMMAND $<TARGET_FILE:odeval> run -p spring --plugin $<TARGET_FILE:test_plugin_leapfrog> --dt 0.1 --t-end 1
                 --every 10)
set_tests_properties(cli.run_plugin PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "\n1,0,0,0,0,0,0,10.499085530642397,0,0,-0.03621255335705126,0,0,")

# Velocity Verlet's run in float: the state rounded to float (10.3 becomes
# 10.300000190734863), stepped in float, written in double. The figures at
# t = 1 are those of an independent float32 simulation (numpy) of the
# method's equations, digit for digit; double gives 10.499085530642397.
add_test(NAME cli.run_float
         COMMAND $<TARGET_FILE:odeval> run -p spring -i velocity-verlet --dt 0.1 --t-end 1 --every 10 --precision float)
set_tests_properties(cli.run_float PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "\n1,0,0,0,0,0,0,10.499085426330566,0,0,-0.03621251881122589,0,0,")

# A plugin's failures in a study are rows, not crashes: a failed step names
# its status and message, a NaN state is a divergence.
add_test(NAME cli.plugin_failures_are_rows
         COMMAND $<TARGET_FILE:odeval> drift -p spring --plugin $<TARGET_FILE:test_plugin_failing_step>
                 --plugin $<TARGET_FILE:test_plugin_nan_step> --format csv -q --no-cache
                 --out ${_out}/plugin_failures_are_rows)
set_tests_properties(cli.plugin_failures_are_rows PROPERTIES LABELS cli TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "status 7: the solver gave up,[^\n]*\nspring,nan-step,[^\n]*,diverged at t = 1.1 \\(a state that is not finite\\),")

# The dt advisor on the command line, and its report: a table and one
# error-against-cost figure per problem.
add_test(NAME cli.advise.run COMMAND $<TARGET_FILE:odeval> advise -p spring -p cloth --size 4 -i symplectic-euler
         -i velocity-verlet -i rk4 --target position=1e-3 -q --no-cache --out ${_out}/advise)
set_tests_properties(cli.advise.run PROPERTIES LABELS cli FIXTURES_SETUP advise_results
  PASS_REGULAR_EXPRESSION "[|] spring [|] rk4 [|] double [|] 0.001 [|][^\n]*[|] true [|] [0-9]+ [|] fit held")
# ... and on a plugin, which it advises like a built-in method.
add_test(NAME cli.advise.plugin COMMAND $<TARGET_FILE:odeval> advise -p spring --plugin $<TARGET_FILE:test_plugin_leapfrog>
         --target position=1e-3 -q --no-cache --out ${_out}/advise_plugin)
set_tests_properties(cli.advise.plugin PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "[|] spring [|] leapfrog [|] double [|] 0.001 [|][^\n]*[|] fit held")
# ... and in float, below float's floor on the spring: not reachable, with the
# smallest error the ladder found (docs/studies.md, near 2.7e-5 at 3.4e-3).
add_test(NAME cli.advise.float COMMAND $<TARGET_FILE:odeval> advise -p spring -i velocity-verlet
         --target position=1e-6 --precision float -q --no-cache --out ${_out}/advise_float)
set_tests_properties(cli.advise.float PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "[|] spring [|] velocity-verlet [|] float [|] 1e-06 [|][^\n]*[|] not reachable in float; the best is [^\n]*[|] not_reachable_in_float [|]")
if(ODEVAL_PYTHON)
  add_test(NAME cli.advise.report COMMAND $<TARGET_FILE:odeval> report ${_out}/advise)
  set_tests_properties(cli.advise.report PROPERTIES LABELS cli FIXTURES_REQUIRED advise_results
    PASS_REGULAR_EXPRESSION "odeval report: 2 figures")
endif()

# The README's example is a real run: its table agrees with what the command writes.
add_test(NAME cli.readme_example COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.py
         $<TARGET_FILE:odeval> ${PROJECT_SOURCE_DIR}/README.md ${_out}/readme_example)
set_tests_properties(cli.readme_example PROPERTIES LABELS cli TIMEOUT 60)

# The repository carries its own docs: every link and every docs/ page named in
# the sources exists, and nothing points outside the repository.
add_test(NAME docs.links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES LABELS cli TIMEOUT 60)

# A method's parameters, in any order, come back in the tables spelt canonically.
add_test(NAME cli.integrator_parameters
         COMMAND odeval convergence -p spring -i xpbd:iterations=1,substeps=8 --no-cache --format csv
                 --out ${_out}/integrator_parameters)
set_tests_properties(cli.integrator_parameters PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "spring,\"xpbd:substeps=8,iterations=1\",")
