add_executable(skinwbc-demo main.cpp)
target_link_libraries(skinwbc-demo PRIVATE skinwbc_io CLI11::CLI11)
install(TARGETS skinwbc-demo)
