# Verification against exact or published answers, one folder per module.
cfddem_add_subfolders(${CMAKE_CURRENT_SOURCE_DIR})
