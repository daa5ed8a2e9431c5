add_executable(skinwbc-flash main.cpp)
target_link_libraries(skinwbc-flash PRIVATE skinwbc_io skinwbc_cli)
install(TARGETS skinwbc-flash)
