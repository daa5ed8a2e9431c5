# The DDS types: IDL generated from common/ by skinwbc-protogen, compiled by Cyclone's idlc (C).
find_program(SKINWBC_IDLC idlc REQUIRED)  # from cyclonedds-tools
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen}/skinwbc/msg)
add_custom_command(
  OUTPUT ${gen}/skinwbc.idl ${gen}/skinwbc/msg/topics.hpp
  COMMAND skinwbc-protogen --idl ${gen}/skinwbc.idl --cxx ${gen}/skinwbc/msg/topics.hpp --idl-header skinwbc.h
  DEPENDS skinwbc-protogen
  COMMENT "Generating skinwbc.idl from the packet definition")
add_custom_command(
  OUTPUT ${gen}/skinwbc.c ${gen}/skinwbc.h
  COMMAND ${SKINWBC_IDLC} -Wno-implicit-extensibility -o ${gen} ${gen}/skinwbc.idl
  DEPENDS ${gen}/skinwbc.idl
  COMMENT "idlc skinwbc.idl")

add_library(skinwbc_msgs STATIC ${gen}/skinwbc.c ${gen}/skinwbc.h ${gen}/skinwbc/msg/topics.hpp)
set_target_properties(skinwbc_msgs PROPERTIES EXPORT_NAME msgs POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinwbc_msgs PUBLIC $<BUILD_INTERFACE:${gen}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/skinwbc/gen>)
target_link_libraries(skinwbc_msgs PUBLIC CycloneDDS::ddsc)
install(TARGETS skinwbc_msgs EXPORT skinwbcTargets)
install(FILES ${gen}/skinwbc.h ${gen}/skinwbc.idl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinwbc/gen)
install(FILES ${gen}/skinwbc/msg/topics.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinwbc/gen/skinwbc/msg)
