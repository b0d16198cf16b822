# libFuzzer targets of the input parsers (README "Hardening"): built with clang only, in a build
# folder of their own (cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCFDDEM_FUZZ=ON).
# Seeds and the inputs fuzzing found are under tests/corpus/fuzz/<target>/.
function(cfddem_fuzz_target name)
  cmake_parse_arguments(F "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

cfddem_fuzz_target(fuzz_scene DEPS cfddem_scene)
cfddem_fuzz_target(fuzz_campaign DEPS cfddem_campaign)
cfddem_fuzz_target(fuzz_literature DEPS cfddem_literature cfddem_advise)
cfddem_fuzz_target(fuzz_units DEPS cfddem_core)
cfddem_fuzz_target(fuzz_checkpoint DEPS cfddem_core)
cfddem_fuzz_target(fuzz_bed DEPS cfddem_dem)
cfddem_fuzz_target(fuzz_foam DEPS cfddem_casemesh)
cfddem_fuzz_target(fuzz_mfix DEPS cfddem_casemesh)
add_custom_target(fuzz_targets DEPENDS fuzz_scene fuzz_campaign fuzz_literature fuzz_units fuzz_checkpoint fuzz_bed fuzz_foam fuzz_mfix)
