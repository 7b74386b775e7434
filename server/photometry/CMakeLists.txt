# Photometric files (IES LM-63, EULUMDAT) and the bilinear intensity model the engine's
# guaranteed ranges are relative to. No engine, protobuf or gRPC: its own small library.
add_library(luxbound_photometry
  src/intensity_distribution.cpp
  src/number_tokens.cpp
  src/symmetry_expansion.cpp
  src/ies_parser.cpp
  src/ldt_parser.cpp
  src/luminous_opening.cpp
  src/photometric_summary.cpp
)
target_include_directories(luxbound_photometry PUBLIC include PRIVATE .)
target_link_libraries(luxbound_photometry
  PUBLIC absl::status absl::statusor absl::strings
  PRIVATE luxbound_flags)
