add_executable(skinwbc-boards main.cpp)
target_link_libraries(skinwbc-boards PRIVATE skinwbc_io CLI11::CLI11)
install(TARGETS skinwbc-boards)
