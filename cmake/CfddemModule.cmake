# Helpers shared by every module: one static library per module folder, with the
# project's warning set, includes rooted at the repository top ("solver/core/units.hpp").

function(cfddem_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(CFDDEM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# cfddem_module(<target> SOURCES <files...> [DEPS <targets...>])
function(cfddem_module target)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${target} STATIC ${M_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${M_DEPS})
  cfddem_warnings(${target})
endfunction()

# cfddem_program(<target> <output-name> SOURCES <files...> DEPS <targets...>)
function(cfddem_program target output_name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${target} ${M_SOURCES})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output_name})
  target_link_libraries(${target} PRIVATE ${M_DEPS})
  cfddem_warnings(${target})
endfunction()

# Folders named in CFDDEM_SKIP_MODULES (a ;-list, e.g. "gas;dem") are left out of the
# build, with their tests: for building a subset while a module is being written.
set(CFDDEM_SKIP_MODULES "" CACHE STRING "module folders to leave out of the build")

# Adds every listed subfolder that has a CMakeLists.txt, so modules can land one at a time.
macro(cfddem_add_present_subdirectories)
  foreach(sub ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt AND NOT sub IN_LIST CFDDEM_SKIP_MODULES)
      add_subdirectory(${sub})
    endif()
  endforeach()
endmacro()

# Adds every subfolder of <folder> that has a CMakeLists.txt (tests/unit/<module>/ and the like).
function(cfddem_add_subfolders folder)
  file(GLOB dirs LIST_DIRECTORIES true ${folder}/*)
  foreach(dir ${dirs})
    get_filename_component(module ${dir} NAME)
    if(EXISTS ${dir}/CMakeLists.txt AND NOT module IN_LIST CFDDEM_SKIP_MODULES)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
