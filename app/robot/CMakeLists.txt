# grasp-robot: the simulated robot and camera as DDS extended components.
add_executable(grasp-robot main.cpp)
target_link_libraries(grasp-robot PRIVATE gw::middleware)
install(TARGETS grasp-robot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
