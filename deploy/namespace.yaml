apiVersion: v1
kind: Namespace
metadata:
  name: bicameral
  labels:
    app.kubernetes.io/part-of: bicameral
    # The pods fit the "restricted" Pod Security Standard; enforce it.
    pod-security.kubernetes.io/enforce: restricted
    pod-security.kubernetes.io/enforce-version: latest
