# Envoy (v3 API) in front of luxbound-server, as deploy/compose.yaml runs it: browsers speak
# gRPC-Web to :8443 (the grpc_web filter turns it into gRPC), other clients gRPC, both over
# TLS with the server's certificate (/etc/envoy/tls, deploy/secrets/tls in compose). Envoy
# talks TLS to the server too, checking its certificate against ca.crt and the name
# "server". The `authorization: Bearer` header passes through to the server, which checks it.
#
# Timeouts: WatchJob is a server stream that stays open for a whole job (minutes to hours)
# and is silent between progress events, so the route timeout (15 s by default), the
# per-stream maximum duration and the stream idle timeout (5 min by default) are all
# disabled. A client's own deadline (the grpc-timeout header) still applies.
static_resources:
  listeners:
    - name: luxbound_ingress
      address:
        socket_address: { address: 0.0.0.0, port_value: 8443 }
      filter_chains:
        - transport_socket:
            name: envoy.transport_sockets.tls
            typed_config:
              "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.DownstreamTlsContext
              common_tls_context:
                alpn_protocols: ["h2", "http/1.1"]
                tls_certificates:
                  - certificate_chain: { filename: /etc/envoy/tls/tls.crt }
                    private_key: { filename: /etc/envoy/tls/tls.key }
          filters:
            - name: envoy.filters.network.http_connection_manager
              typed_config:
                "@type": type.googleapis.com/envoy.extensions.filters.network.http_connection_manager.v3.HttpConnectionManager
                stat_prefix: luxbound_ingress
                codec_type: AUTO
                stream_idle_timeout: 0s
                access_log:
                  - name: envoy.access_loggers.stdout
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.access_loggers.stream.v3.StdoutAccessLog
                route_config:
                  name: luxbound
                  virtual_hosts:
                    - name: luxbound
                      domains: ["*"]
                      # CORS for browser front ends on other origins. Narrow the origin to
                      # your front end's, e.g. `- exact: "https://lighting.example.com"`.
                      typed_per_filter_config:
                        envoy.filters.http.cors:
                          "@type": type.googleapis.com/envoy.extensions.filters.http.cors.v3.CorsPolicy
                          allow_origin_string_match:
                            - safe_regex: { regex: ".*" }
                          allow_methods: "POST, OPTIONS"
                          allow_headers: "content-type,x-grpc-web,x-user-agent,grpc-timeout,authorization,keep-alive,user-agent,cache-control,content-transfer-encoding,x-accept-content-transfer-encoding,x-accept-response-streaming"
                          expose_headers: "grpc-status,grpc-message,grpc-status-details-bin"
                          max_age: "86400"
                      routes:
                        - match: { prefix: "/" }
                          route:
                            cluster: luxbound_server
                            timeout: 0s
                            max_stream_duration:
                              max_stream_duration: 0s
                              # 0s: use the client's grpc-timeout as it is, without a cap.
                              grpc_timeout_header_max: 0s
                http_filters:
                  - name: envoy.filters.http.grpc_web
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.grpc_web.v3.GrpcWeb
                  - name: envoy.filters.http.cors
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.cors.v3.Cors
                  - name: envoy.filters.http.router
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.router.v3.Router

  clusters:
    - name: luxbound_server
      type: STRICT_DNS  # the compose service name `server`
      connect_timeout: 5s
      lb_policy: ROUND_ROBIN
      # gRPC needs HTTP/2 to the upstream (the v3 home of http2_protocol_options).
      typed_extension_protocol_options:
        envoy.extensions.upstreams.http.v3.HttpProtocolOptions:
          "@type": type.googleapis.com/envoy.extensions.upstreams.http.v3.HttpProtocolOptions
          explicit_http_config:
            http2_protocol_options: {}
      # TLS to the server, which listens with TLS only.
      transport_socket:
        name: envoy.transport_sockets.tls
        typed_config:
          "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.UpstreamTlsContext
          sni: server
          common_tls_context:
            alpn_protocols: ["h2"]
            validation_context:
              trusted_ca: { filename: /etc/envoy/tls/ca.crt }
              match_typed_subject_alt_names:
                - san_type: DNS
                  matcher: { exact: server }
      # The server's grpc.health.v1.Health (open without a token): NOT_SERVING while it
      # drains takes it out.
      health_checks:
        - timeout: 2s
          interval: 10s
          unhealthy_threshold: 2
          healthy_threshold: 1
          grpc_health_check: {}
      load_assignment:
        cluster_name: luxbound_server
        endpoints:
          - lb_endpoints:
              - endpoint:
                  address:
                    socket_address: { address: server, port_value: 50051 }
