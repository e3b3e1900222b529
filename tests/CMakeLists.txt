find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(cfq_tests
  main.cpp
  core/atomic_file_test.cpp
  core/number_text_test.cpp
  scenario/bad_corpus_test.cpp
  scenario/emit_test.cpp
  scenario/keys_test.cpp
  scenario/loader_test.cpp
  scenario/starter_test.cpp
  scenario/occupancy_grid_test.cpp
  scenario/variant_selection_test.cpp
  discretisation/auto_partition_test.cpp
  discretisation/partition_repair_test.cpp
  discretisation/piece_cuts_test.cpp
  discretisation/pieces_test.cpp
  discretisation/room_cores_test.cpp
  discretisation/room_segmentation_test.cpp
  discretisation/constraints_test.cpp
  experiment/recording_environment_test.cpp
  experiment/comparison_test.cpp
  experiment/flow_maps_test.cpp
  experiment/outputs_test.cpp
  experiment/request_test.cpp
  experiment/plan_test.cpp
  experiment/execute_test.cpp
  experiment/persist_test.cpp
  experiment/load_test.cpp
  experiment/spaces_test.cpp
  experiment/live_curves_test.cpp
  experiment/standing_test.cpp
  experiment/sweep_table_test.cpp
  experiment/best_q_record_test.cpp
  experiment/scenario_map_test.cpp
  experiment/run_record_test.cpp
  experiment/runner_test.cpp
  discretisation/free_space_test.cpp
  discretisation/headings_test.cpp
  discretisation/lattice_test.cpp
  discretisation/macro_states_test.cpp
  learning/compulsory_flow_test.cpp
  learning/door_test.cpp
  learning/macro_learners_test.cpp
  learning/cfq_settings_test.cpp
  learning/after_episode_test.cpp
  learning/macro_model_test.cpp
  learning/schedule_test.cpp
  learning/escape_routes_test.cpp
  learning/flow_model_test.cpp
  learning/planner_test.cpp
  learning/ground_planner_test.cpp
  learning/lattice_planner_test.cpp
  learning/learners_test.cpp
  learning/q_learning_test.cpp
  learning/q_table_test.cpp
  learning/value_iteration_test.cpp
  world/backends_test.cpp
  world/box2d_world_test.cpp
  world/episode_outcome_test.cpp
  world/motion_primitives_test.cpp
  world/pose_constraints_test.cpp
  world/pose_search_test.cpp
  world/clearance_field_test.cpp
  world/drive_actions_test.cpp
  world/conformance_test.cpp
  world/grid_world_test.cpp
  world/layout_test.cpp
  world/sampling_test.cpp
  world/vector_environment_test.cpp
)
target_include_directories(cfq_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(cfq_tests PRIVATE cfq::cfq Catch2::Catch2 nlohmann_json::nlohmann_json)
target_compile_definitions(cfq_tests PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
# A name CTest cannot pass back whole (a semicolon splits it) matches no test: fail rather than pass empty.
catch_discover_tests(cfq_tests EXTRA_ARGS --warn NoTests)

# The areas are layers: no include runs up them (docs/architecture.md).
add_test(NAME layers.includes COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/dev/check_layers.py ${PROJECT_SOURCE_DIR})

# The command line, as a user runs it: exit codes and the lines it prints.
set(CFQ ${PROJECT_BINARY_DIR}/cfq)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(SCENARIOS ${PROJECT_SOURCE_DIR}/scenarios)
function(cfq_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND bash ${EXPECT} ${code} ${pattern} ${CFQ} ${ARGN})
endfunction()
cfq_cli_test(check.house 0 "all constraints hold" check ${SCENARIOS}/house.yaml)
# cfq init: a starter scenario for a map, which passes cfq check as written; its refusals say what to give.
cfq_cli_test(init.depot 0 "wrote .*depot-start.yaml: 202 x 103 cells of 0.15 m, the goal at \\(2.025, 13.325\\)"
             init ${SCENARIOS}/maps/depot/depot.yaml --goal-pixel 40,40 --force
             --out ${CMAKE_CURRENT_BINARY_DIR}/init/depot-start.yaml)
cfq_cli_test(init.depot_checks 0 "all constraints hold" check ${CMAKE_CURRENT_BINARY_DIR}/init/depot-start.yaml)
set_tests_properties(cli.init.depot_checks PROPERTIES DEPENDS cli.init.depot)
cfq_cli_test(init.exists 2 "^cfq: .*depot-start.yaml exists: --force replaces it$"
             init ${SCENARIOS}/maps/depot/depot.yaml --goal-pixel 40,40 --out ${CMAKE_CURRENT_BINARY_DIR}/init/depot-start.yaml)
set_tests_properties(cli.init.exists PROPERTIES DEPENDS cli.init.depot)
cfq_cli_test(init.no_goal 2 "^cfq: give the goal: --goal X,Y \\(m\\) or --goal-pixel U,V$"
             init ${SCENARIOS}/maps/depot/depot.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/init/none.yaml)
cfq_cli_test(init.goal_unreachable 2 "^cfq: the starter for this map is refused: .*: start: no free cell outside the goal reaches the goal$"
             init ${SCENARIOS}/maps/depot/depot.yaml --goal-pixel 0,0 --out ${CMAKE_CURRENT_BINARY_DIR}/init/pocket.yaml)
cfq_cli_test(init.image_not_yaml 2 "^cfq: .*depot.pgm: .* is a PGM image: give the map's YAML descriptor"
             init ${SCENARIOS}/maps/depot/depot.pgm --goal 2,13 --out ${CMAKE_CURRENT_BINARY_DIR}/init/image.yaml)
add_test(NAME cli.check.one_variant
         COMMAND bash ${EXPECT} 0 "^variants: cfq-16$"
                 bash -c "echo variants: $(${CFQ} check ${SCENARIOS}/house.yaml --variant cfq-16 | sed -n 's/^variant \\(.*\\):$/\\1/p')")
cfq_cli_test(check.unknown_variant 2 "^cfq: .*house.yaml: no variant 'nope' \\(there are: q-100x100, coarse-q-16, cfq-16, cfq-online-16, planner-ground\\)$"
             check ${SCENARIOS}/house.yaml --variant nope)
cfq_cli_test(check.advice_on_uniform_blocks 1 "advice: uniform blocks cut this floor's rooms apart: macro_states: \\{auto: \\{\\}\\}"
             check ${CMAKE_CURRENT_SOURCE_DIR}/data/advice/uniform.yaml)
cfq_cli_test(check.advice_on_coarse_cells 0 "advice: discretisation.cells 60 x 40 gives cells of 0.50 x 0.39 m, wider than the robot \\(0.30 m across\\).*\\[202, 103\\] gives cells of about its radius"
             check ${CMAKE_CURRENT_SOURCE_DIR}/data/advice/coarse.yaml)
cfq_cli_test(run.warns_on_coarse_cells 0 "cfq: warning: variant cfq: discretisation.cells 60 x 40 gives cells"
             run ${CMAKE_CURRENT_SOURCE_DIR}/data/advice/coarse.yaml --runs 1 --episodes 1 --set experiment.max_steps=5
             --no-plots --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/coarse)
cfq_cli_test(check.sample.box2d 0 "C2 sampled \\(box2d, 5000 random decisions.*holds \\(0 transitions"
             check ${SCENARIOS}/house.yaml --sample 5000)
cfq_cli_test(check.sample.grid 0 "C2 sampled \\(grid, 50000 random decisions.*holds \\(0 transitions"
             check ${SCENARIOS}/house.yaml --sample 50000 --set physics.backend=grid)
cfq_cli_test(check.sample.square4 1 "C2 sampled \\(box2d.*violated"
             check ${SCENARIOS}/house.yaml --sample 20000 --set discretisation.lattice=square4
             --set robot.command=direction)
# What a violation means for a run, said where it is found.
cfq_cli_test(check.violated_says_what_run_does 1
             "^some constraints are violated: cfq run learns on these states all the same, with a warning"
             check ${SCENARIOS}/house.yaml --sample 20000 --set discretisation.lattice=square4
             --set robot.command=direction)
cfq_cli_test(check.sample.square4.line 0 "C2 sampled \\(box2d, 20000 random decisions.*: holds \\(0 transitions"
             check ${SCENARIOS}/house.yaml --sample 20000 --set discretisation.lattice=square4)
cfq_cli_test(check.headings 0 "\\|S\\| = 90000 = 10000 cells x 9 heading bins \\(8 sectors and at rest. C1-C3 below are for the cells\\)"
             check ${SCENARIOS}/house.yaml --set discretisation.headings=8)
cfq_cli_test(check.violated 1 "split into 2 parts" check ${SCENARIOS}/house.yaml --set "macro_states.uniform=[5,5]")
cfq_cli_test(check.bad 2 "^.*tests/data/bad/radius_negative.yaml:5:11: robot.radius: must be in \\[0.001, 10\\], got -0.15$"
             check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/radius_negative.yaml)
cfq_cli_test(check.bad_set 2 "^--set\\[1\\]:1:1: learning.gamma: must be in \\(0, 1\\], got 7$"
             check ${SCENARIOS}/house.yaml --set learning.gamma=7)
cfq_cli_test(check.missing_file 2 "cannot read file" check ${SCENARIOS}/no-such-file.yaml)
cfq_cli_test(usage 2 "^cfq: A subcommand is required \\(cfq --help\\)$")
cfq_cli_test(unknown_subcommand 2 "^cfq: unknown subcommand 'frobnicate' \\(one of run, compare, check, init, simulate, flow, map, report, replay\\)$"
             frobnicate)
cfq_cli_test(run.warns_on_constraints 0 "cfq: warning: variant cfq-16: its macro-states violate C1 \\(m7: its free cells are split into 2 parts\\)"
             run ${SCENARIOS}/house.yaml --set "macro_states.uniform=[5,5]" --set physics.backend=grid --runs 1 --episodes 2
             --no-plots --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/run-warns)
cfq_cli_test(run.strict 2 "^cfq: --strict: variant coarse-q-16: its macro-states violate C1"
             run ${SCENARIOS}/house.yaml --set "macro_states.uniform=[5,5]" --strict --out ${CMAKE_CURRENT_BINARY_DIR}/run-strict)
# A run under way or stopped has no summary.json yet, only curves.live.csv (here made from a finished run's
# curves.csv): cfq report draws its curves so far.
add_test(NAME report.unfinished_run
         COMMAND bash ${EXPECT} 0 "^report page: Curves so far, figure curves-so-far.png$" bash -c
                 "set -e; \"$0\" run \"$2\" --runs 2 --episodes 40 --set physics.backend=grid --no-plots --quiet --force --out \"$1\" > /dev/null 2>&1; mv \"$1/curves.csv\" \"$1/curves.live.csv\"; rm \"$1/summary.json\"; \"$0\" report \"$1\" > /dev/null; echo \"report page: $(grep -o 'Curves so far' \"$1/report.html\" | head -1), figure $(ls \"$1/figures\")\""
                 ${CFQ} ${CMAKE_CURRENT_BINARY_DIR}/unfinished-run ${SCENARIOS}/house.yaml)
# A key set but unused under the resolved settings is said (issue 33): replay where the model plans.
cfq_cli_test(check.unused_setting 0 "unused: learning.cfq.replay = unused \\(given 4\\): learning.cfq.planning resolves to model"
             check ${SCENARIOS}/house.yaml --variant cfq-16 --set learning.cfq.replay=4)
# --variant on a finished output: the other variants' runs stay in summary.json (issue 34).
add_test(NAME cli.run.variant_keeps_others
         COMMAND bash ${EXPECT} 0 "^5 variants: q-100x100 coarse-q-16 cfq-16 cfq-online-16 planner-ground$" bash -c
                 "set -e; o=(--runs 1 --episodes 20 --set physics.backend=grid --set experiment.final_window=10 --no-plots --quiet --out \"$1\"); \"$0\" run \"$2\" \"\${o[@]}\" --force > /dev/null 2>&1; \"$0\" run \"$2\" \"\${o[@]}\" --variant cfq-16 --force > /dev/null 2>&1; /usr/bin/python3 -c 'import json,sys; v=[x[\"name\"] for x in json.load(open(sys.argv[1]))[\"variants\"]]; print(len(v), \"variants:\", *v)' \"$1/summary.json\""
                 ${CFQ} ${CMAKE_CURRENT_BINARY_DIR}/run-variant-keeps ${SCENARIOS}/house.yaml)
# From an empty output folder, so that the Best-Q run is computed (a kept one is reused and not counted).
add_test(NAME cli.run.progress_counts_best_q
         COMMAND bash ${EXPECT} 0 "cfq run: 100%  runs 6/6 " bash -c
                 "rm -rf \"$1\" && exec \"$0\" run \"$2\" --runs 1 --episodes 30 --set physics.backend=grid --no-plots --set 'experiment.reference.best_q={episodes: 20, eval_episodes: 10}' --out \"$1\""
                 ${CFQ} ${CMAKE_CURRENT_BINARY_DIR}/run-progress ${SCENARIOS}/house.yaml)
cfq_cli_test(simulate.replay_not_a_video 2 "^cfq: --replay: the file must end in .gif or .mp4"
             simulate ${SCENARIOS}/house.yaml --episodes 1 --replay out.txt)
cfq_cli_test(simulate.bad_constant 2 "^cfq: --policy constant:abc: the action must be in \\[0, 8\\)$"
             simulate ${SCENARIOS}/house.yaml --policy constant:abc --episodes 1)
cfq_cli_test(run.unwritable_out 3 "^cfq: cannot create the folder '/proc/cfq-no-such-folder': No such file or directory \\(ENOENT\\)$"
             run ${SCENARIOS}/house.yaml --runs 1 --episodes 2 --no-plots --quiet --set physics.backend=grid
             --out /proc/cfq-no-such-folder)
# Results are never replaced silently: a second run into the same folder is refused without --resume or --force.
add_test(NAME cli.run.refuses_results
         COMMAND bash ${EXPECT} 2 "^cfq: output directory '.*/run-twice' already holds results: --resume continues them, --force replaces them$" bash -c
                 "rm -rf \"$1\" && \"$0\" run \"$2\" --runs 1 --episodes 5 --set physics.backend=grid --no-plots --quiet --out \"$1\" && exec \"$0\" run \"$2\" --runs 1 --episodes 5 --set physics.backend=grid --no-plots --quiet --out \"$1\""
                 ${CFQ} ${CMAKE_CURRENT_BINARY_DIR}/run-twice ${SCENARIOS}/house.yaml)
cfq_cli_test(run.force_excludes_resume 2 "^cfq: --resume excludes --force \\(cfq --help\\)$"
             run ${SCENARIOS}/house.yaml --force --resume)
# A sweep: one row per point in sweep.csv and the printed table.
cfq_cli_test(run.sweep 0 "^wrote .*run-sweep/sweep.csv$"
             run ${SCENARIOS}/sweeps/n_min.yaml --runs 2 --episodes 400 --no-plots --quiet --force
             --set "sweep={learning.flow.n_min: [5, 17], learning.flow.gamma: [0.97]}"
             --out ${CMAKE_CURRENT_BINARY_DIR}/run-sweep)
# --variant chooses variants of a file by name; an unknown name lists the known ones; --set cannot set variants.
cfq_cli_test(run.variant_unknown 2 "^cfq: .*house.yaml: no variant 'nope' \\(there are: q-100x100, coarse-q-16, cfq-16, cfq-online-16, planner-ground\\)$"
             run ${SCENARIOS}/house.yaml --variant nope --no-plots --quiet)
add_test(NAME cli.run.variant COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variant.sh ${CFQ} ${SCENARIOS}/house.yaml
         ${CMAKE_CURRENT_BINARY_DIR}/run-variant)
cfq_cli_test(check.set_variants 2 "^--set\\[1\\]:1:1: variants: variants cannot be set with --set \\(they are expanded first\\). choose them with --variant NAME or edit the file$"
             check ${SCENARIOS}/house.yaml --set variants=null)
cfq_cli_test(version 0 "^cfq [0-9]+\\.[0-9]+\\.[0-9]+$" --version)
cfq_cli_test(threads_cap 2 "^cfq: --threads: Value 100000 not in range 0 to 1024 \\(cfq --help\\)$"
             run ${SCENARIOS}/house.yaml --threads 100000)
cfq_cli_test(device_target 3 "cannot write '/dev/full': it exists and is not a regular file"
             simulate ${SCENARIOS}/house.yaml --episodes 1 --trace /dev/full --set experiment.max_steps=20)
# Maps cfq was not made for: the Nav2 depot (unknown space, keepout and speed masks), an office, a hall.
cfq_cli_test(check.depot.json 0 "\"cut_off_states\":828,.*\"macro_states\":38,.*\"patch_states\":\\{\"slow-50\":2893,\"slow-75\":3784\\},.*\"reachable_starts\":33224"
             check ${SCENARIOS}/maps/depot.yaml --json)
cfq_cli_test(check.office 0 "all constraints hold" check ${SCENARIOS}/maps/office.yaml)
cfq_cli_test(check.hall 0 "all constraints hold" check ${SCENARIOS}/maps/hall.yaml)
cfq_cli_test(check.house_offset 0 "all constraints hold" check ${SCENARIOS}/maps/house-offset.yaml)
cfq_cli_test(check.shared_once 0 "^S: as variant q-100x100$" check ${SCENARIOS}/house.yaml)
cfq_cli_test(check.lattice_limit 2 "discretisation.cells: 7000 x 7000 = 49000000 cells exceed the limit of 4000000"
             check ${SCENARIOS}/house.yaml --set "discretisation.cells=[7000,7000]")
cfq_cli_test(map.depot 0 "cfq-auto/macro-states.png" map ${SCENARIOS}/maps/depot.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/map-depot)
# Variants on one floor with the same macro-states share one picture, in the folder of a learner that has them.
cfq_cli_test(map.shared_picture 0 "variant cfq-16: as variant coarse-q-16" map ${SCENARIOS}/house.yaml --set physics.backend=grid --out ${CMAKE_CURRENT_BINARY_DIR}/map-house)
# Start points over an included random start: the message says how to replace it, and the replacement works.
cfq_cli_test(simulate.points_over_random 2 "start: give either random or points, not both .*--set start.random=null"
             simulate ${SCENARIOS}/house.yaml --set "start.points=[[2,2]]" --episodes 1
             --trace ${CMAKE_CURRENT_BINARY_DIR}/points.csv)
cfq_cli_test(simulate.points_replace_random 0 "wrote .*points2.csv: 1 episodes"
             simulate ${SCENARIOS}/house.yaml --set "start.points=[[3,6.5]]" --set start.random=null --episodes 1
             --set experiment.max_steps=50 --trace ${CMAKE_CURRENT_BINARY_DIR}/points2.csv)
cfq_cli_test(simulate.trace 0 "wrote .*trace.csv: 2 episodes"
             simulate ${SCENARIOS}/house.yaml --episodes 2 --trace ${CMAKE_CURRENT_BINARY_DIR}/trace.csv
             --set experiment.max_steps=200)
cfq_cli_test(flow 0 "wrote .*flow/flow.txt, n_tf_mean.csv, r_tf.csv: [0-9]+ of 8876 free cells in R_TF"
             flow ${SCENARIOS}/house.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/flow)
add_test(NAME cli.flow.closed_pipe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/closed_pipe.sh ${CFQ}
         ${SCENARIOS}/house.yaml ${CMAKE_CURRENT_BINARY_DIR}/flow-pipe)
# The HTML report in headless Chromium and the replays as files (tools/setup.sh installs chromium and ffmpeg).
add_test(NAME report.browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/check.sh ${CFQ} ${SCENARIOS}
         ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(report.browser PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "cfq replay wrote")
find_program(CFQ_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# Figures the docs quote from cfq check, against the command (issue 34): fails when a doc drifts.
add_test(NAME docs.figures COMMAND ${CFQ_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/figures.py ${CFQ}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.figures PROPERTIES PASS_REGULAR_EXPRESSION "every figure of [0-9]+ sentences matches")
# A run shorter than its final window: the report says the window is the whole run (issue 34).
add_test(NAME report.short_run_window
         COMMAND bash ${EXPECT} 0 "^each run's last 20 episodes$"
                 bash -c "${CFQ} run ${SCENARIOS}/house.yaml --variant cfq-16 --runs 1 --episodes 20 --quiet --force --set physics.backend=grid --out ${CMAKE_CURRENT_BINARY_DIR}/short-run > /dev/null 2>&1 && grep -o \"each run's last [0-9]* episodes\" ${CMAKE_CURRENT_BINARY_DIR}/short-run/report.html")
# The macro-state figures' labels (mN as cfq check names them) and the goal (issue 34).
add_test(NAME report.macro_labels COMMAND ${CFQ_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/macro_labels.py ${CFQ}
         ${SCENARIOS} ${CMAKE_CURRENT_BINARY_DIR}/macro-labels)
set_tests_properties(report.macro_labels PROPERTIES PASS_REGULAR_EXPRESSION "16 macro-states labelled on their own cells")
# cfq report and replay on damaged folders and unwritable outputs, cfq run whose figures cannot be written.
add_test(NAME report.damaged COMMAND ${CFQ_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/damaged.py ${CFQ}
         ${SCENARIOS} ${CMAKE_CURRENT_BINARY_DIR}/damaged)
set_tests_properties(report.damaged PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "every damaged or unwritable case handled"
                     FIXTURES_SETUP results_folder)
# The readers of report and replay under 15 s of mutated results folders (the good folder report.damaged made).
add_test(NAME report.fuzz_readers_15s COMMAND ${CFQ_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report/fuzz_results.py
         ${CMAKE_CURRENT_BINARY_DIR}/damaged/good 15)
set_tests_properties(report.fuzz_readers_15s PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED results_folder LABELS fuzz
                     PASS_REGULAR_EXPRESSION "no other error")
cfq_cli_test(run.small 0 "figures/curves.png"
             run ${SCENARIOS}/house.yaml --runs 2 --episodes 300 --threads 2 --quiet --set physics.backend=grid
             --force --out ${CMAKE_CURRENT_BINARY_DIR}/run-small)
cfq_cli_test(compare 0 "compare/oil/figures/curves.png"
             compare ${SCENARIOS}/slippery/normal.yaml ${SCENARIOS}/slippery/oil.yaml --runs 1 --episodes 4 --quiet
             --set experiment.block=2 --set experiment.final_window=2 --set experiment.max_steps=3000
             --force --out ${CMAKE_CURRENT_BINARY_DIR}/compare)
cfq_cli_test(simulate.learnt 0 "wrote .*learnt.csv: 2 episodes, [0-9]+ decisions, 2 reached the goal"
             simulate ${CMAKE_CURRENT_BINARY_DIR}/run-small/tables/cfq-16/scenario.yaml
             --policy ${CMAKE_CURRENT_BINARY_DIR}/run-small/tables/cfq-16 --episodes 2
             --trace ${CMAKE_CURRENT_BINARY_DIR}/learnt.csv)
set_tests_properties(cli.simulate.learnt PROPERTIES DEPENDS cli.run.small)
cfq_cli_test(run.accent 0 "maps/__.csv|report.html"
             run ${CMAKE_CURRENT_SOURCE_DIR}/data/names/accent.yaml --force --quiet
             --out ${CMAKE_CURRENT_BINARY_DIR}/run-accent)
cfq_cli_test(replay.accent 0 "wrote .*accent.gif: 1 episode, [0-9]+ frames"
             replay ${CMAKE_CURRENT_BINARY_DIR}/run-accent é --out ${CMAKE_CURRENT_BINARY_DIR}/run-accent/accent.gif)
set_tests_properties(cli.replay.accent PROPERTIES DEPENDS cli.run.accent)
add_test(NAME install.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check.sh ${PROJECT_BINARY_DIR}
                                           ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package PROPERTIES PASS_REGULAR_EXPRESSION "cells 10000")
if(CFQ_PYTHON_BUILT)
  add_test(NAME install.python COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check.sh ${PROJECT_BINARY_DIR}
                                       ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.python PROPERTIES ENVIRONMENT "CFQ_PYTHON_INSTALL_DIR=${CFQ_PYTHON_INSTALL_DIR}"
                       PASS_REGULAR_EXPRESSION "installed python module: cfq.make_env ok, observation \\(4,\\)")
endif()

# 60 s of libFuzzer over the input readers, in its own clang build below this one (docs/reliability.md).
if(CFQ_FUZZ_SMOKE)
  find_program(CFQ_CLANG clang++-14)
  if(CFQ_CLANG)
    add_test(NAME fuzz.readers_60s COMMAND bash ${PROJECT_SOURCE_DIR}/tools/dev/fuzz.sh 60 ${PROJECT_BINARY_DIR}/fuzz)
    set_tests_properties(fuzz.readers_60s PROPERTIES TIMEOUT 1800 LABELS fuzz)
  else()
    message(WARNING "CFQ_FUZZ_SMOKE: clang++-14 not found (CFQ_FUZZ=1 bash tools/setup.sh); no fuzz test")
  endif()
endif()

# The Python module's tests (pytest), with Debian's interpreter and the module from this build tree.
if(CFQ_PYTHON_BUILT)
  add_test(NAME python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CFQ_SOURCE_DIR=${PROJECT_SOURCE_DIR};CFQ_BINARY_DIR=${PROJECT_BINARY_DIR}"
                       TIMEOUT 600)
else()
  add_test(NAME python.pytest COMMAND ${CMAKE_COMMAND} -E echo "skipped: the Python module is not built (pybind11-dev, python3-dev)")
  set_tests_properties(python.pytest PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

# The real Gymnasium and Stable-Baselines3 (issue 31): their sources in CFQ_EXT_DIR (../shared/ext beside the
# clone), unpacked into the build tree at test time and put on PYTHONPATH; skipped with a message where that
# folder or the module is absent, so that a machine without them passes. SB3 needs Debian's python3-torch,
# python3-cloudpickle and python3-pandas, which tools/setup.sh installs only where the folder is there.
set(CFQ_EXT_DIR "${PROJECT_SOURCE_DIR}/../shared/ext" CACHE PATH "Gymnasium's and SB3's source archives (tests only)")
file(GLOB CFQ_EXT_GYMNASIUM "${CFQ_EXT_DIR}/gymnasium-*.tar.gz")
file(GLOB CFQ_EXT_SB3 "${CFQ_EXT_DIR}/stable-baselines3-*.tar.gz")
set(CFQ_EXT_BUILD ${PROJECT_BINARY_DIR}/ext)
if(CFQ_PYTHON_BUILT AND CFQ_EXT_GYMNASIUM AND CFQ_EXT_SB3)
  add_test(NAME python.real_libraries_unpack
           COMMAND bash -c "rm -rf '${CFQ_EXT_BUILD}' && mkdir -p '${CFQ_EXT_BUILD}' && tar -xzf '${CFQ_EXT_GYMNASIUM}' -C '${CFQ_EXT_BUILD}' && tar -xzf '${CFQ_EXT_SB3}' -C '${CFQ_EXT_BUILD}'")
  set_tests_properties(python.real_libraries_unpack PROPERTIES FIXTURES_SETUP real_libraries)
  add_test(NAME python.real_libraries
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_real_gymnasium.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_real_sb3.py)
  set_tests_properties(python.real_libraries PROPERTIES
                       FIXTURES_REQUIRED real_libraries
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CFQ_EXT_BUILD}/gymnasium-src:${CFQ_EXT_BUILD}/sb3-src;SB3_LOGDIR=${CMAKE_CURRENT_BINARY_DIR}/sb3-logs;CFQ_SOURCE_DIR=${PROJECT_SOURCE_DIR};CFQ_BINARY_DIR=${PROJECT_BINARY_DIR}"
                       TIMEOUT 600 FAIL_REGULAR_EXPRESSION "[0-9]+ (failed|errors?)")
else()
  add_test(NAME python.real_libraries COMMAND ${CMAKE_COMMAND} -E echo
           "skipped: no Gymnasium and Stable-Baselines3 sources in ${CFQ_EXT_DIR} (or no Python module): the stand-ins in tests/python/stub test the API")
  set_tests_properties(python.real_libraries PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

# The transfer sequence's check (tools/transfer.py, docs/transfer.md): a later task finds the flow an earlier one
# writes, and a flow no task writes is named with exit code 2. From the source root, as the script is run.
if(Python_EXECUTABLE)
  set(CFQ_TRANSFER ${PROJECT_SOURCE_DIR}/tools/transfer.py)
  add_test(NAME transfer.sequence_checks
           COMMAND bash ${EXPECT} 0 "the sequence of 4 tasks finds every flow it names" ${Python_EXECUTABLE}
                   ${CFQ_TRANSFER} --check scenarios/transfer/task-1.yaml scenarios/transfer/task-2.yaml
                   scenarios/transfer/task-3.yaml scenarios/transfer/task-4.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME transfer.names_missing_output
           COMMAND bash ${EXPECT} 2 "orphan.yaml: learning.flow.file: '.*no-such-task/tables/cfq-online-16/flow.txt' does not exist \\(no earlier task of the sequence writes it\\)"
                   ${Python_EXECUTABLE} ${CFQ_TRANSFER} --check scenarios/transfer/task-1.yaml
                   tests/data/transfer/orphan.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# MPI runs (docs/cluster.md): mpirun -np 2 against one process.
find_program(CFQ_MPIRUN mpirun)
if(TARGET cfq_mpi AND CFQ_MPIRUN)
  add_test(NAME mpi.two_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check.sh ${CFQ} ${SCENARIOS}/house.yaml
                                      ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  set_tests_properties(mpi.two_ranks PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "a failing rank ended the job")
else()
  add_test(NAME mpi.two_ranks COMMAND ${CMAKE_COMMAND} -E echo "skipped: cfq is built without MPI (libopenmpi-dev, openmpi-bin)")
  set_tests_properties(mpi.two_ranks PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
