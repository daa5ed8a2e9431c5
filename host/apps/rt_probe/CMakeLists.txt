add_executable(skinwbc-rt-probe main.cpp)
target_link_libraries(skinwbc-rt-probe PRIVATE skinwbc_control skinwbc_rt skinwbc_cli)
target_compile_definitions(skinwbc-rt-probe PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
install(TARGETS skinwbc-rt-probe)
