add_executable(skinwbc-image main.cpp)
target_link_libraries(skinwbc-image PRIVATE skinwbc_io skinwbc_cli)
install(TARGETS skinwbc-image)
