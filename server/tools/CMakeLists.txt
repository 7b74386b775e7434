# luxbound-ff: the form-factor probe (JSON lines in, JSON lines out; see luxbound-ff --help).
add_executable(luxbound-ff
  luxbound_ff.cpp
  ff_request.cpp
  ff_evaluate.cpp
  line_reader.cpp
)
target_link_libraries(luxbound-ff PRIVATE luxbound_engine luxbound_flags nlohmann_json::nlohmann_json)
