# luxbound-server, secure by default: TLS with the Secret luxbound-tls (tls.crt, tls.key,
# ca.crt) and bearer tokens from the Secret luxbound-tokens (key `tokens`); the pod does not
# start until both exist (deploy/README.md shows how to make them). Exactly one replica: the
# SQLite job store lives on a ReadWriteOnce volume and must have a single writer. Several
# replicas: ../k8s-replicas (the PostgreSQL job store).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: luxbound-server
  labels:
    app.kubernetes.io/component: server
spec:
  replicas: 1
  # Recreate, not RollingUpdate: the old pod lets go of the volume (and re-queues its
  # running jobs) before the new one opens the store.
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: luxbound
      app.kubernetes.io/component: server
  template:
    metadata:
      labels:
        app.kubernetes.io/name: luxbound
        app.kubernetes.io/component: server
    spec:
      # Above the server's shutdown-grace-seconds (20).
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001  # the image's luxbound user
        runAsGroup: 10001
        fsGroup: 10001  # makes the volume writable for it
        fsGroupChangePolicy: OnRootMismatch
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: server
          image: luxbound:latest  # built from the top-level Dockerfile; push it to your registry
          imagePullPolicy: IfNotPresent
          # The image's entrypoint adds --listen 0.0.0.0:50051, --data-dir, --tls-cert
          # /etc/luxbound/tls/tls.crt, --tls-key /etc/luxbound/tls/tls.key and --tokens
          # /etc/luxbound/tokens/tokens.
          args: ["--config", "/etc/luxbound/config/server.toml"]
          ports:
            - name: grpc
              containerPort: 50051
          env:
            - name: TMPDIR  # SQLite's temporary files, on the emptyDir below
              value: /tmp
          # The gRPC health service (open without a token). Kubernetes' own gRPC probes
          # cannot speak TLS, so the probes run `luxbound health` in the container, which
          # checks the server's certificate (its names include localhost) against ca.crt.
          startupProbe:
            exec:
              command: ["luxbound", "health", "--server", "localhost:50051",
                        "--tls-ca", "/etc/luxbound/tls/ca.crt"]
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            exec:
              command: ["luxbound", "health", "--server", "localhost:50051",
                        "--tls-ca", "/etc/luxbound/tls/ca.crt"]
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 1
          livenessProbe:
            exec:
              command: ["luxbound", "health", "--server", "localhost:50051",
                        "--tls-ca", "/etc/luxbound/tls/ca.crt"]
            periodSeconds: 20
            timeoutSeconds: 5
            failureThreshold: 3
          # One job at a time with 4 threads (configmap.yaml); the engine's default memory
          # budget per solve is 4 GiB.
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "4"
              memory: 6Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: data
              mountPath: /var/lib/luxbound
            - name: config
              mountPath: /etc/luxbound/config
              readOnly: true
            - name: tls
              mountPath: /etc/luxbound/tls
              readOnly: true
            # A directory mount (not subPath): a Secret update swaps the files in place, the
            # server notices within a second and reloads the tokens.
            - name: tokens
              mountPath: /etc/luxbound/tokens
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: luxbound-data
        - name: config
          configMap:
            name: luxbound-server-config
        - name: tmp
          emptyDir: {}
        - name: tls
          secret:
            secretName: luxbound-tls
            defaultMode: 0440  # readable by the fsGroup (10001)
        - name: tokens
          secret:
            secretName: luxbound-tokens
            defaultMode: 0440
