add_executable(skinwbc-motor-sim main.cpp)
target_link_libraries(skinwbc-motor-sim PRIVATE skinwbc_control skinwbc_io skinwbc_rt skinwbc_sim CLI11::CLI11)
target_compile_definitions(skinwbc-motor-sim PRIVATE SKINWBC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/host/model/robots")
install(TARGETS skinwbc-motor-sim)
