cfddem_module(cfddem_criteria SOURCES pcm_verdict.cpp resolution_verdict.cpp sweep_verdicts.cpp
  DEPS cfddem_results cfddem_analysis fmt::fmt)
