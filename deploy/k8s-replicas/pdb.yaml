# Voluntary disruptions (node drains, upgrades) take at most one replica at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: luxbound-server
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: luxbound
      app.kubernetes.io/component: server
