# kubectl apply -k deploy/   (set the namespace and the image here)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: bicameral
resources:
  - namespace.yaml
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
  - gateway-deployment.yaml
  - gateway-service.yaml
images:
  - name: bicameral/bicameral-server
    newName: registry.example.com/bicameral/bicameral-server
    newTag: 0.1.0
  - name: bicameral/bicameral-gateway
    newName: registry.example.com/bicameral/bicameral-gateway
    newTag: 0.1.0
