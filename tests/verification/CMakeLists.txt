# Verification against exact or published answers, one folder per module.
cfddem_add_present_subdirectories(coupling dem gas)
