add_executable(skinwbc-controller main.cpp dds_side.cpp)
find_package(Threads REQUIRED)
target_link_libraries(skinwbc-controller PRIVATE skinwbc_control skinwbc_estimation skinwbc_io skinwbc_rt CLI11::CLI11 Threads::Threads)
install(TARGETS skinwbc-controller)
