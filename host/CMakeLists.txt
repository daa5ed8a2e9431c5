find_package(CycloneDDS REQUIRED)
find_package(CLI11 REQUIRED)
# The tools' shared command-line rules (skinwbc/cli.hpp).
add_library(skinwbc_cli INTERFACE)
target_include_directories(skinwbc_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli/include)
target_link_libraries(skinwbc_cli INTERFACE CLI11::CLI11)
# skinwbc/data_dir.hpp: the build tree's binaries fall back on the source tree's data.
target_compile_definitions(skinwbc_cli INTERFACE $<BUILD_INTERFACE:SKINWBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}">)
# Installed tools find their data in <prefix>/share/skinwbc, in the source tree's layout.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/model/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/skinwbc/host/model/robots)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/sim/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/skinwbc/host/sim/scenarios)

add_subdirectory(msgs)  # idlc's generated C: not ours, so before our warnings
# Every target of ours below: warnings are errors (GCC 12's false positives in Eigen aside).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra> $<$<COMPILE_LANGUAGE:CXX>:-Werror>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wno-array-bounds> $<$<COMPILE_LANGUAGE:CXX>:-Wno-stringop-overflow> $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
add_subdirectory(tools/protogen)
add_subdirectory(tools/mjcf_twin)
add_subdirectory(tools/image)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(rt)
add_subdirectory(runtime)
add_subdirectory(sim)
add_subdirectory(apps/demo)
add_subdirectory(apps/candump)
add_subdirectory(apps/boards)
add_subdirectory(apps/flash)
add_subdirectory(apps/rt_probe)
add_subdirectory(apps/motor_sim)
add_subdirectory(apps/controller)
add_subdirectory(apps/monitor)
add_subdirectory(apps/skin_record)
add_subdirectory(apps/poke_sim)

# Umbrella target for downstream projects: find_package(skinwbc) + skinwbc::host.
add_library(skinwbc_host INTERFACE)
add_library(skinwbc::host ALIAS skinwbc_host)
target_link_libraries(skinwbc_host INTERFACE skinwbc_common skinwbc_msgs skinwbc_io skinwbc_model skinwbc_estimation skinwbc_control skinwbc_rt skinwbc_runtime)
set_target_properties(skinwbc_host PROPERTIES EXPORT_NAME host)
install(TARGETS skinwbc_host EXPORT skinwbcTargets)
