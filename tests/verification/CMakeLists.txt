# Verification against exact or published answers, one folder per module.
file(GLOB verification_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${verification_dirs})
  get_filename_component(module ${dir} NAME)
  if(EXISTS ${dir}/CMakeLists.txt AND NOT module IN_LIST CFDDEM_SKIP_MODULES)
    add_subdirectory(${dir})
  endif()
endforeach()
