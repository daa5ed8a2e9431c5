add_executable(skinwbc-controller main.cpp dds_side.cpp)
find_package(Threads REQUIRED)
target_link_libraries(skinwbc-controller PRIVATE skinwbc_runtime skinwbc_io skinwbc_cli Threads::Threads)
install(TARGETS skinwbc-controller)
