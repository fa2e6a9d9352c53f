# One library per folder; each depends only on the ones below it:
#
#   cli        the subcommands (the stratosat program only parses arguments)
#   render     headless OSMesa frames and the MP4 through ffmpeg      (not needed to run a scenario)
#   validation engine-vs-analytic comparisons
#   mission    a station-keeping mission's figures and track files (GeoJSON, KML)
#   sim        running a scenario: stepping, samples, metrics, outputs; scenario files (io/scenario)
#   mujoco     the MJCF, the engine model and its callbacks            control  the 4-level controller
#   analytic   the Lagrange reference model (Eigen)
#   geo        WGS84 latitude and longitude of the balloon (GeographicLib)
#   env        atmosphere (USSA76), wind fields (profiles, soundings, NetCDF), turbulence
#   model      parameters, state, frames, aerodynamic law
#   io         TOML input, input errors, atomic output files, output folders, SHA-256
# Every header is included by its path below src/, e.g. "model/params.h".

add_library(stratosat_io io/toml_input.cc io/atomic_file.cc io/output_folder.cc io/sha256.cc
                         io/path_component.cc)
target_include_directories(stratosat_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stratosat_io PUBLIC tomlplusplus::tomlplusplus)

add_library(stratosat_model model/params.cc model/aero.cc model/quadrature.cc model/tether_drag.cc)
target_link_libraries(stratosat_model PUBLIC stratosat_io Eigen3::Eigen)

# geodesy on WGS84 (GeographicLib): the balloon's latitude and longitude on the globe
add_library(stratosat_geo geo/moving_frame.cc)
target_include_directories(stratosat_geo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stratosat_geo PUBLIC stratosat_geographiclib)

# the atmosphere and the wind fields (files read here); each source file adds itself below
add_library(stratosat_env env/two_level_wind.cc env/environment.cc)
target_link_libraries(stratosat_env PUBLIC stratosat_model stratosat_geo)
target_sources(stratosat_env PRIVATE env/ussa76.cc)
target_sources(stratosat_env PRIVATE env/superpressure.cc)
target_sources(stratosat_env PRIVATE env/text_lines.cc)
target_sources(stratosat_env PRIVATE env/wind_profile.cc)
target_sources(stratosat_env PRIVATE env/sounding_levels.cc)
target_sources(stratosat_env PRIVATE env/profile_csv.cc)
target_sources(stratosat_env PRIVATE env/igra2.cc)
target_sources(stratosat_env PRIVATE env/uwyo.cc)
target_sources(stratosat_env PRIVATE env/portable_math.cc)
target_sources(stratosat_env PRIVATE env/random_stream.cc)
target_sources(stratosat_env PRIVATE env/dryden.cc)
target_sources(stratosat_env PRIVATE env/turbulent_wind.cc)
# bit-identical random streams and gusts on every platform (env/portable_math.h): no fused
# multiply-add contraction, which GCC does by default on FMA targets and clang within expressions
set_source_files_properties(env/portable_math.cc env/random_stream.cc env/dryden.cc
                            env/turbulent_wind.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_sources(stratosat_env PRIVATE env/cf_time.cc)
target_sources(stratosat_env PRIVATE env/netcdf_reader.cc)
target_sources(stratosat_env PRIVATE env/gridded_wind.cc)
target_sources(stratosat_env PRIVATE env/globe_wind.cc)
target_link_libraries(stratosat_env PRIVATE stratosat_netcdf)

add_library(stratosat_analytic analytic/lagrange_model.cc analytic/analytic_plant.cc
            analytic/chain_dynamics.cc analytic/analytic_chain.cc)
target_link_libraries(stratosat_analytic PUBLIC stratosat_model Eigen3::Eigen)
target_sources(stratosat_analytic PRIVATE analytic/cable_equilibrium.cc analytic/hanging_chain_modes.cc)

add_library(stratosat_control control/trajectory.cc control/smooth_schedule.cc
                              control/balloon_tracking.cc
                              control/controller_error.cc control/controller_preconditions.cc
                              control/tether_control.cc control/sail_yaw_reference.cc
                              control/yaw_control.cc control/hierarchical_controller.cc
                              control/step_stability.cc)
target_link_libraries(stratosat_control PUBLIC stratosat_analytic)
target_sources(stratosat_control PRIVATE control/observation.cc)

add_library(stratosat_mujoco mujoco/mjcf_builder.cc mujoco/engine_model.cc mujoco/warning_text.cc
                             mujoco/force_callbacks.cc mujoco/engine_sim.cc
                             mujoco/mujoco_messages.cc mujoco/mjcf_load.cc mujoco/mjcf_check.cc
                             mujoco/mjcf_references.cc)
target_link_libraries(stratosat_mujoco PUBLIC stratosat_env Eigen3::Eigen mujoco::mujoco)
# the segmented tether (issue 10): its MJCF (tinyxml2) and its simulation, observed by the chord
target_sources(stratosat_mujoco PRIVATE mujoco/chain_mjcf.cc mujoco/chain_sim.cc)
target_link_libraries(stratosat_mujoco PUBLIC stratosat_control PRIVATE tinyxml2::tinyxml2)

add_library(stratosat_validation validation/validation.cc)
target_link_libraries(stratosat_validation PUBLIC stratosat_mujoco stratosat_analytic)

# scenario files: io/ by concern, a library of its own because it needs the controller's
# configuration and preconditions (the fuzzer links it alone)
add_library(stratosat_scenario io/scenario.cc io/scenario_environment.cc io/scenario_mission.cc)
target_link_libraries(stratosat_scenario PUBLIC stratosat_control stratosat_env)

# a mission's figures and its track files (GeoJSON, KML)
add_library(stratosat_mission mission/mission_metrics.cc mission/track_output.cc)
target_link_libraries(stratosat_mission PUBLIC stratosat_geo nlohmann_json::nlohmann_json)

add_library(stratosat_sim sim/sample.cc sim/interrupt.cc sim/run_failure.cc
                          sim/scenario_run.cc
                          sim/run_scenario.cc sim/run_metrics.cc sim/environment_summary.cc
                          sim/wind_profile_table.cc sim/environment_guard.cc
                          sim/step_convergence.cc)
target_link_libraries(stratosat_sim PUBLIC stratosat_scenario stratosat_control stratosat_mujoco
                                           stratosat_mission nlohmann_json::nlohmann_json)

find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(stratosat_render render/offscreen_context.cc render/frame_renderer.cc
                             render/frame_queue.cc render/text_painter.cc
                             render/video_encoder.cc render/render_run.cc)
# a segmented tether in the video: its bow, the shape panel, the display model (tinyxml2); the
# analytic engines drawn in the MuJoCo models
target_sources(stratosat_render PRIVATE render/tether_bow.cc render/bow_panel.cc
                                        render/chain_display.cc
                                        render/analytic_display.cc)
target_include_directories(stratosat_render PRIVATE ${OSMESA_INCLUDE_DIR})
# libOSMesa is loaded with dlopen at the first render (render/offscreen_context.cc), not linked:
# with it (and LLVM) linked every start of the program took ~0.1 s more
get_filename_component(OSMESA_LIBRARY_REAL ${OSMESA_LIBRARY} REALPATH)
target_compile_definitions(stratosat_render PRIVATE
                           STRATOSAT_OSMESA_LIBRARY="${OSMESA_LIBRARY_REAL}")
find_package(Threads REQUIRED)
target_link_libraries(stratosat_render PUBLIC stratosat_mujoco PRIVATE ${CMAKE_DL_LIBS}
                                              Threads::Threads tinyxml2::tinyxml2)

# campaigns (Monte Carlo, sweeps): threads, and MPI ranks when OpenMPI is installed
add_library(stratosat_campaign campaign/campaign_file.cc campaign/member_sampling.cc
                               campaign/member_run.cc campaign/member_record.cc
                               campaign/campaign_outputs.cc campaign/campaign_runner.cc
                               campaign/mpi_session.cc)
target_link_libraries(stratosat_campaign PUBLIC stratosat_sim Threads::Threads)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_compile_definitions(stratosat_campaign PRIVATE STRATOSAT_HAVE_MPI)
  target_link_libraries(stratosat_campaign PRIVATE MPI::MPI_CXX)
endif()
set(STRATOSAT_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)

add_library(stratosat_cli cli/commands.cc)
target_link_libraries(stratosat_cli PUBLIC stratosat_sim stratosat_validation stratosat_render
                                           stratosat_campaign)

add_executable(stratosat cli/main.cc)
target_link_libraries(stratosat PRIVATE stratosat_cli CLI11::CLI11)
target_compile_definitions(stratosat PRIVATE STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")
# the program is built at the top of the build folder (./build/stratosat, as README says)
set_target_properties(stratosat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
