add_executable(skinwbc-boards main.cpp)
target_link_libraries(skinwbc-boards PRIVATE skinwbc_io skinwbc_cli)
install(TARGETS skinwbc-boards)
