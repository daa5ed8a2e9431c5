add_executable(skinwbc-controller main.cpp dds_side.cpp)
find_package(Threads REQUIRED)
target_link_libraries(skinwbc-controller PRIVATE skinwbc_control skinwbc_estimation skinwbc_io skinwbc_rt skinwbc_cli Threads::Threads)
install(TARGETS skinwbc-controller)
