# The base Deployment as stateless replicas over PostgreSQL.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: luxbound-server
spec:
  replicas: 3
  # Replicas share no volume, so they can be replaced one at a time; a stopping pod re-queues
  # its running jobs (or, if killed, their leases expire) and another replica takes them.
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 1
      maxSurge: 1
  template:
    spec:
      # Above the server's shutdown-grace-seconds (20): running jobs finish or are re-queued.
      terminationGracePeriodSeconds: 30
      containers:
        - name: server
          # --store from the Secret (a URL without a password), the replica id from the pod
          # name; Kubernetes expands $(VAR) in args.
          args: ["--config", "/etc/luxbound/config/server.toml", "--store", "$(LUXBOUND_STORE)",
                 "--replica-id", "$(POD_NAME)", "--lease-seconds", "15"]
          env:
            - name: POD_NAME
              valueFrom:
                fieldRef:
                  fieldPath: metadata.name
            - name: LUXBOUND_STORE
              valueFrom:
                secretKeyRef:
                  name: luxbound-postgres
                  key: url
            # libpq reads it; it is never on the command line or in the logs.
            - name: PGPASSWORD
              valueFrom:
                secretKeyRef:
                  name: luxbound-postgres
                  key: password
      volumes:
        # No PersistentVolumeClaim: the entrypoint's --data-dir is unused with PostgreSQL.
        - name: data
          persistentVolumeClaim: null
          emptyDir: {}
