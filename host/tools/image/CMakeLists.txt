add_executable(skinwbc-image main.cpp)
target_link_libraries(skinwbc-image PRIVATE skinwbc_io CLI11::CLI11)
install(TARGETS skinwbc-image)
