add_executable(skinwbc-flash main.cpp)
target_link_libraries(skinwbc-flash PRIVATE skinwbc_io CLI11::CLI11)
install(TARGETS skinwbc-flash)
