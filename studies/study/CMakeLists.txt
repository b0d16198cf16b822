cfddem_program(cfddem_study_program cfddem-study SOURCES main.cpp DEPS cfddem_campaign CLI11::CLI11)
