add_executable(skinwbc-candump main.cpp)
target_link_libraries(skinwbc-candump PRIVATE skinwbc_io skinwbc_cli)
install(TARGETS skinwbc-candump)
