cfddem_module(cfddem_results SOURCES campaign_results.cpp run_metrics.cpp under_way_readings.cpp experiment.cpp particle_snapshot.cpp published_profiles.cpp
  DEPS cfddem_signal cfddem_core nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(cfddem_results PUBLIC CFDDEM_VALIDATION_DATA="${PROJECT_SOURCE_DIR}/validation-data")
