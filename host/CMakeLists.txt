find_package(CycloneDDS REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(tools/protogen)
add_subdirectory(tools/mjcf_twin)
add_subdirectory(msgs)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(apps/demo)
add_subdirectory(apps/candump)
add_subdirectory(apps/boards)

# Umbrella target for downstream projects: find_package(skinwbc) + skinwbc::host.
add_library(skinwbc_host INTERFACE)
add_library(skinwbc::host ALIAS skinwbc_host)
target_link_libraries(skinwbc_host INTERFACE skinwbc_common skinwbc_msgs skinwbc_io skinwbc_model)
set_target_properties(skinwbc_host PROPERTIES EXPORT_NAME host)
install(TARGETS skinwbc_host EXPORT skinwbcTargets)
