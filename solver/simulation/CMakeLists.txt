cfddem_module(cfddem_simulation SOURCES initial_bed.cpp memory_check.cpp probe_recorder.cpp simulation.cpp tracked_particle_probe.cpp checkpoint.cpp field_average_output.cpp scene_compatibility.cpp probe_points.cpp probe_point_intervals.cpp
  DEPS cfddem_scene cfddem_coupling cfddem_probes cfddem_io)

# summary.json names the commit that built the solver (cmake/SourceCommit.cmake, every build).
set(CFDDEM_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated/cfddem_source_commit.hpp)
add_custom_target(cfddem_source_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CFDDEM_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/SourceCommit.cmake
  BYPRODUCTS ${CFDDEM_COMMIT_HEADER} COMMENT "" VERBATIM)
add_dependencies(cfddem_simulation cfddem_source_commit)
target_include_directories(cfddem_simulation PRIVATE ${PROJECT_BINARY_DIR}/generated)
