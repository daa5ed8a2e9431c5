add_executable(skinwbc-candump main.cpp)
target_link_libraries(skinwbc-candump PRIVATE skinwbc_io CLI11::CLI11)
install(TARGETS skinwbc-candump)
