luxbound_fuzz_coverage()
add_subdirectory(photometry)
add_subdirectory(engine)
add_subdirectory(api)
add_subdirectory(tools)
add_subdirectory(render)
add_subdirectory(service)

# luxbound-server: the gRPC service (server/service/).
find_package(CLI11 CONFIG REQUIRED)
add_executable(luxbound-server main.cpp)
target_link_libraries(luxbound-server PRIVATE luxbound_service CLI11::CLI11 luxbound_flags)
