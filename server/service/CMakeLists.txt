# The gRPC jobs service: job stores (SQLite; PostgreSQL for replicas), worker pool, progress broadcast, the
# LightingAnalysis implementation and the server assembly that luxbound-server runs.
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(spdlog REQUIRED)
# Token hashes (SHA-256) and PEM checks; gRPC itself links the same OpenSSL.
find_package(OpenSSL REQUIRED)
# The PostgreSQL job store (Debian's libpqxx-dev is libpqxx 6.4, over libpq).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)
pkg_check_modules(PQ REQUIRED IMPORTED_TARGET libpq)

add_library(luxbound_service STATIC
  bearer_auth.cpp
  database_url.cpp
  eta.cpp
  grpc_status.cpp
  job_events.cpp
  job_id.cpp
  job_proto.cpp
  job_runner.cpp
  job_store_status.cpp
  lease_keeper.cpp
  live_job.cpp
  lighting_analysis_service.cpp
  logging.cpp
  luxbound_server.cpp
  map_request_proto.cpp
  page_token.cpp
  postgres_job_store.cpp
  render_map_rpc.cpp
  request_fingerprint.cpp
  retention_sweeper.cpp
  running_jobs.cpp
  server_credentials.cpp
  sqlite_database.cpp
  sqlite_job_store.cpp
  stored_solution.cpp
  store_integrity.cpp
  store_write_monitor.cpp
  stream_result_rpc.cpp
  tenant_quotas.cpp
  tenant_tokens.cpp
  token_file_watcher.cpp
  token_hash.cpp
  undecodable_request.cpp
  watch_job_poller.cpp
  watch_job_reactor.cpp
  worker_pool.cpp
)
# Headers are included as "server/service/<name>.h".
target_include_directories(luxbound_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(luxbound_service
  PUBLIC luxbound_service_proto luxbound_api luxbound_engine luxbound_render gRPC::grpc++
         gRPC::grpc++_reflection SQLite::SQLite3 PkgConfig::PQXX PkgConfig::PQ OpenSSL::Crypto
         spdlog::spdlog absl::status absl::statusor
         absl::strings absl::str_format absl::time
  PRIVATE luxbound_flags)
luxbound_unity_build(luxbound_service SEPARATE postgres_job_store.cpp render_map_rpc.cpp)
