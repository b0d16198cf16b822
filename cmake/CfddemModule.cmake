# Helpers shared by every module: one static library per module folder, with the
# project's warning set, includes rooted at the repository top ("solver/core/units.hpp").
#
# A module's include root holds only itself: build/include/<target>/<its folder>, a link to its
# sources. It reaches the headers of the modules it links (PUBLIC, so transitively) and no
# others: an #include of a module it does not depend on does not compile. (Which of those edges
# the design allows is .ci/layering's check.)
function(cfddem_include_root target)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  set(${target}_include_root ${root} PARENT_SCOPE)
endfunction()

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
  cfddem_include_root(${target})
  target_include_directories(${target} PUBLIC ${${target}_include_root})
  target_link_libraries(${target} PUBLIC ${M_DEPS})
  cfddem_warnings(${target})
endfunction()

# cfddem_program(<target> <output-name> SOURCES <files...> DEPS <targets...>)
function(cfddem_program target output_name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${target} ${M_SOURCES})
  cfddem_include_root(${target})
  target_include_directories(${target} PRIVATE ${${target}_include_root})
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

