find_package(CLI11 REQUIRED)
add_executable(skinwbc-protogen main.cpp)
target_link_libraries(skinwbc-protogen PRIVATE skinwbc_common CLI11::CLI11)
install(TARGETS skinwbc-protogen)
