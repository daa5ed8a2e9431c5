add_executable(skinwbc-demo main.cpp)
target_link_libraries(skinwbc-demo PRIVATE skinwbc_io skinwbc_cli)
install(TARGETS skinwbc-demo)
