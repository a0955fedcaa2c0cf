# The page and its API on one origin, for the ingress (HTTP/1.1 or 2: the
# Connect protocol streams over either). A ClusterIP Service: browsers make
# short calls through the ingress, which spreads them over the gateways.
apiVersion: v1
kind: Service
metadata:
  name: bicameral-gateway
  labels:
    app.kubernetes.io/name: bicameral-gateway
    app.kubernetes.io/part-of: bicameral
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: bicameral-gateway
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
