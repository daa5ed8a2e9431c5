add_executable(skinwbc-rt-probe main.cpp)
target_link_libraries(skinwbc-rt-probe PRIVATE skinwbc_control skinwbc_rt skinwbc_cli)
install(TARGETS skinwbc-rt-probe)
