cfddem_module(cfddem_findings
  SOURCES figure_data.cpp runs_table.cpp adaptive_table.cpp under_way_table.cpp pcm_findings.cpp regime_findings.cpp resolution_findings.cpp pressure_traces.cpp
          convection_findings.cpp speed_findings.cpp term_audit_findings.cpp profile_findings.cpp literature_findings.cpp advice_table.cpp snapshot_figure.cpp campaign_findings.cpp convergence_table.cpp validation_table.cpp
  DEPS cfddem_criteria cfddem_results cfddem_document cfddem_analysis cfddem_plot cfddem_advise cfddem_refmap)
