add_executable(skinwbc-controller main.cpp)
target_link_libraries(skinwbc-controller PRIVATE skinwbc_runtime skinwbc_cli)
install(TARGETS skinwbc-controller)
