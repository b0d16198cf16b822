cfddem_module(cfddem_scene SOURCES scene_parser.cpp scene_sections.cpp scene_checks.cpp resolved_scene.cpp
  DEPS cfddem_coupling cfddem_probes nlohmann_json::nlohmann_json)
