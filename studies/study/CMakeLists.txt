cfddem_program(cfddem_study_program cfddem-study SOURCES main.cpp analyze_command.cpp apriori_check.cpp DEPS cfddem_campaign cfddem_analysis cfddem_advise cfddem_pcmcheck CLI11::CLI11)
