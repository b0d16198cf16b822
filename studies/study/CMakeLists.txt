cfddem_program(cfddem_study_program cfddem-study SOURCES main.cpp analyze_command.cpp DEPS cfddem_campaign cfddem_analysis CLI11::CLI11)
