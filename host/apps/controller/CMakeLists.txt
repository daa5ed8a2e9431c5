add_executable(skinwbc-controller main.cpp)
target_link_libraries(skinwbc-controller PRIVATE skinwbc_control skinwbc_io skinwbc_rt CLI11::CLI11)
install(TARGETS skinwbc-controller)
