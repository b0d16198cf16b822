cfddem_module(cfddem_advise
  SOURCES advice_request.cpp advice_result.cpp advice_text.cpp advice_json.cpp case_advice.cpp case_advice_output.cpp case_input.cpp case_histogram.cpp case_vtu.cpp packed_bed_output.cpp literature_text.cpp literature_json.cpp map_figure.cpp map_labels.cpp figures.cpp
  DEPS cfddem_dem cfddem_refmap cfddem_plot cfddem_casemesh cfddem_pcmcheck nlohmann_json::nlohmann_json)
cfddem_program(cfddem_advise_program cfddem-advise SOURCES main.cpp DEPS cfddem_advise CLI11::CLI11)
