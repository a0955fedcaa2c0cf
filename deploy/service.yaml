# Headless: DNS returns every ready pod's address, so a gRPC client with the
# round_robin policy keeps one HTTP/2 connection per pod and spreads calls
# over them (a ClusterIP Service would pin each client connection to one
# pod). Target: dns:///bicameral-server.<namespace>.svc.cluster.local:50051
apiVersion: v1
kind: Service
metadata:
  name: bicameral-server
  labels:
    app.kubernetes.io/name: bicameral-server
    app.kubernetes.io/part-of: bicameral
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: bicameral-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: kubernetes.io/h2c
