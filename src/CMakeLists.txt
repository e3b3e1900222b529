add_library(cfq
  scenario/config.cpp
  scenario/document.cpp
  scenario/emit.cpp
  scenario/error.cpp
  scenario/geometry.cpp
  scenario/loader.cpp
  scenario/image.cpp
  scenario/maps.cpp
  scenario/occupancy_grid.cpp
  scenario/pgm.cpp
  scenario/reader.cpp
  scenario/starter.cpp
  scenario/referenced_files.cpp
  scenario/variant_documents.cpp
  scenario/variant_file_name.cpp
  scenario/variant_selection.cpp
  discretisation/auto_partition.cpp
  discretisation/constraints.cpp
  discretisation/free_space.cpp
  discretisation/headings.cpp
  discretisation/lattice.cpp
  discretisation/macro_states.cpp
  discretisation/occupancy.cpp
  discretisation/partition_repair.cpp
  discretisation/piece_cuts.cpp
  discretisation/pieces.cpp
  discretisation/room_cores.cpp
  discretisation/room_segmentation.cpp
  discretisation/segmentation_score.cpp
  world/backends.cpp
  world/box2d_world.cpp
  world/clearance_field.cpp
  world/drive_actions.cpp
  world/environment.cpp
  world/grid_world.cpp
  world/layout.cpp
  world/motion_primitives.cpp
  world/pose_constraints.cpp
  world/pose_search.cpp
  world/sampling.cpp
  world/vector_environment.cpp
  core/atomic_file.cpp
  core/folder_lock.cpp
  core/io_error.cpp
  core/number_text.cpp
  core/read_file.cpp
  experiment/best_q_record.cpp
  experiment/comparison.cpp
  experiment/execute.cpp
  experiment/flow_maps.cpp
  experiment/load.cpp
  experiment/request.cpp
  experiment/spaces.cpp
  experiment/outputs.cpp
  experiment/persist.cpp
  experiment/plan.cpp
  experiment/incidents.cpp
  experiment/recording_environment.cpp
  experiment/run_record.cpp
  experiment/runner.cpp
  experiment/scenario_map.cpp
  experiment/live_curves.cpp
  experiment/standing.cpp
  experiment/sweep_table.cpp
  learning/best_q.cpp
  learning/after_episode.cpp
  learning/cfq_learning.cpp
  learning/cfq_settings.cpp
  learning/macro_model.cpp
  learning/escape_routes.cpp
  learning/coarse_q_learning.cpp
  learning/compulsory_flow.cpp
  learning/flow_learning.cpp
  learning/flow_model.cpp
  learning/external_learner.cpp
  learning/learners.cpp
  learning/make_agent.cpp
  learning/fixed_policy.cpp
  learning/ground_planner.cpp
  learning/lattice_planner.cpp
  learning/planner.cpp
  learning/q_learning.cpp
  learning/q_table.cpp
  learning/schedule.cpp
  learning/straight_runs.cpp
  learning/value_iteration.cpp
)
add_library(cfq::cfq ALIAS cfq)
# Position-independent, so that the Python extension (a shared object) can link the static library.
set_target_properties(cfq PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(cfq PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cfq PUBLIC cfq_options Eigen3::Eigen box2d::box2d nlohmann_json::nlohmann_json
                                 OpenMP::OpenMP_CXX
                          PRIVATE yaml-cpp)

# Map images in PNG are decoded by Debian's stb_image (header-only; the implementation is compiled once, in
# scenario/image.cpp).
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
target_include_directories(cfq PRIVATE ${STB_INCLUDE_DIR})

# The MPI runner (experiment/distributed), for the cfq program's MPI jobs: a library of its own, so that cfq
# and its users need MPI only when they ask for it.
if(CFQ_MPI AND MPI_CXX_FOUND)
  add_library(cfq_mpi STATIC experiment/distributed.cpp)
  add_library(cfq::mpi ALIAS cfq_mpi)
  target_link_libraries(cfq_mpi PUBLIC cfq MPI::MPI_CXX)
  target_compile_definitions(cfq_mpi PUBLIC CFQ_HAS_MPI)
endif()
