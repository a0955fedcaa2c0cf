# bicameral-gateway: the browser page and the Connect / gRPC-Web endpoints of
# bicameral.v1.Mesher (client/web/server.mjs, image docker/Dockerfile.gateway),
# forwarding every call to the servers over gRPC. It parses and copies
# messages but meshes nothing: small, and scaled by hand (two for
# availability). --upstream names the servers' headless Service: the gateway
# resolves it to every ready pod and spreads the calls over them, one HTTP/2
# connection per pod (re-resolved every 30 s).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: bicameral-gateway
  labels:
    app.kubernetes.io/name: bicameral-gateway
    app.kubernetes.io/component: gateway
    app.kubernetes.io/part-of: bicameral
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: bicameral-gateway
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: bicameral-gateway
        app.kubernetes.io/component: gateway
        app.kubernetes.io/part-of: bicameral
    spec:
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: gateway
          image: bicameral/bicameral-gateway:0.1.0
          imagePullPolicy: IfNotPresent
          # Appended to the image's ENTRYPOINT (node /app/server.mjs --listen
          # 0.0.0.0:8080 --allow-insecure-remote): plain HTTP behind the
          # cluster's ingress, which terminates TLS.
          args:
            - --upstream=bicameral-server:50051
            - --max-message-mb=256
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          resources:
            requests:
              cpu: 250m
              memory: 512Mi
            limits:
              cpu: "1"
              memory: 1Gi
          # /healthz: the process answers; /readyz: an upstream answers GetStats.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
