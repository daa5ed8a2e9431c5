find_package(CLI11 REQUIRED)
add_executable(skinwbc-protogen main.cpp)
target_link_libraries(skinwbc-protogen PRIVATE skinwbc_common skinwbc_cli)
install(TARGETS skinwbc-protogen)
