# bicameral-server: a stateless gRPC mesher, one pod per 2 cores.
# Calls are CPU-bound and spread over the pods by the clients themselves
# (headless Service + gRPC round_robin: service.yaml, README.md).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: bicameral-server
  labels:
    app.kubernetes.io/name: bicameral-server
    app.kubernetes.io/component: mesher
    app.kubernetes.io/part-of: bicameral
spec:
  # No replicas: the HPA (hpa.yaml) owns the count, and a re-apply must not
  # reset it.
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: bicameral-server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: bicameral-server
        app.kubernetes.io/component: mesher
        app.kubernetes.io/part-of: bicameral
    spec:
      # Above the server's --grace_seconds (20): on SIGTERM the server stops
      # taking calls (GOAWAY), lets the calls in flight finish for up to 20 s,
      # cancels the rest and exits before the kubelet's SIGKILL.
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: bicameral-server
      containers:
        - name: server
          image: bicameral/bicameral-server:0.1.0
          imagePullPolicy: IfNotPresent
          # Appended to the image's ENTRYPOINT (bicameral-server --listen
          # 0.0.0.0:50051 --allow_insecure_remote); plaintext inside the
          # cluster network until the TLS issue lands.
          args:
            - --threads=2  # = the CPU limit (0 would count the node's cores)
            - --grace_seconds=20
            - --max_output_elements=10000000  # ~0.8 GB peak per call, measured ~75 B/element
            - --max_inflight_mb=512  # request bytes held by queued calls; the default 2048 is the whole pod
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
          resources:
            # requests = limits: Guaranteed QoS, whole cores for the workers.
            requests:
              cpu: "2"
              memory: 2Gi
              ephemeral-storage: 64Mi
            limits:
              cpu: "2"
              memory: 2Gi
              ephemeral-storage: 128Mi
          # Native gRPC probes (grpc.health.v1, Kubernetes >= 1.24; GA in
          # 1.27). The health service runs on gRPC's own threads, not on the
          # face workers, so a busy mesher still answers.
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
