# Voluntary disruptions (node drains, upgrades) take one pod at a time; with
# minReplicas 2 at least one keeps serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: bicameral-server
  labels:
    app.kubernetes.io/name: bicameral-server
    app.kubernetes.io/part-of: bicameral
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: bicameral-server
