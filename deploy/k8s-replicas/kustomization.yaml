# N replicas over an external PostgreSQL (deploy/README.md, "Replicas"):
#   kubectl create secret generic luxbound-postgres \
#     --from-literal=url='postgresql://luxbound@postgres.example:5432/luxbound?sslmode=verify-full' \
#     --from-literal=password="$DB_PASSWORD"
#   kubectl apply -k deploy/k8s-replicas
# The base's one-replica Deployment becomes 3 stateless replicas (no volume: the jobs live in
# PostgreSQL), updated one at a time, with a PodDisruptionBudget.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../k8s  # the ConfigMap, the Deployment and the Service
  - pdb.yaml
patches:
  - path: deployment-patch.yaml
  # No volume to claim: the jobs live in PostgreSQL.
  - patch: |-
      $patch: delete
      apiVersion: v1
      kind: PersistentVolumeClaim
      metadata:
        name: luxbound-data
