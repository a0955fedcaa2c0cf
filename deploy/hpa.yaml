# Scale on CPU: a mesher pod is busy exactly when its 2 workers are.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: bicameral-server
  labels:
    app.kubernetes.io/name: bicameral-server
    app.kubernetes.io/part-of: bicameral
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: bicameral-server
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 30
      policies:
        - type: Pods
          value: 2
          periodSeconds: 60
    scaleDown:
      # Calls run for seconds to minutes: shrink slowly.
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 120
