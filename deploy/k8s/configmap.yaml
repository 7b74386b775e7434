# The server's config file, mounted at /etc/luxbound/config/server.toml (keys as in
# deploy/server-config.toml). --listen, --data-dir, TLS and --tokens come from the image's
# entrypoint.
apiVersion: v1
kind: ConfigMap
metadata:
  name: luxbound-server-config
data:
  server.toml: |
    # One job at a time, with every CPU of the container's limit (deployment.yaml: 4).
    # Set threads-per-job explicitly: the default counts the node's CPUs, not the limit.
    workers = 1
    threads-per-job = 4
    max-message-bytes = 268435456
    retention-hours = 168
    log-level = "info"
    log-format = "json"
    shutdown-grace-seconds = 20
    # Per tenant (a tenant per token): at most 100 jobs QUEUED or RUNNING and 8 GiB stored;
    # per job: a budget of at most 1 h, 5 M elements and 4 GiB (the container's limit is 6).
    tenant-max-active-jobs = 100
    tenant-max-stored-bytes = 8589934592
    job-max-seconds = 3600
    job-max-elements = 5000000
    job-max-memory-bytes = 4294967296
