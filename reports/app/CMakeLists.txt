cfddem_program(cfddem_report_program cfddem-report SOURCES main.cpp report_builder.cpp provenance.cpp
  DEPS cfddem_findings CLI11::CLI11)
target_compile_definitions(cfddem_report_program PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
