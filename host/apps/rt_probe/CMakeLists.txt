add_executable(skinwbc-rt-probe main.cpp)
target_link_libraries(skinwbc-rt-probe PRIVATE skinwbc_sim skinwbc_control skinwbc_rt skinwbc_cli)  # sim: Table 5.3's posture
install(TARGETS skinwbc-rt-probe)
