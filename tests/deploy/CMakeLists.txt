# Deployment artefacts that cannot be exercised here (no Docker engine, no
# cluster): checked statically.

# deploy/*.yaml: yamllint, Kubernetes 1.27 schemas (npm kubernetes-models),
# field names (its TypeScript interfaces), project rules, and a self-test.
# The first run installs the npm packages with `npm ci` (package-lock.json)
# into the build tree: the only network use, the npm registry, bounded to 300 s.
add_test(NAME deploy_manifests_lint
  COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/lint/run-lint.sh ${CMAKE_CURRENT_BINARY_DIR}/lint)
set_tests_properties(deploy_manifests_lint PROPERTIES TIMEOUT 480 LABELS "deploy")

# docker/Dockerfile: the build stage runs scripts/install-deps.sh and the
# release preset, the runtime stage is lean, non-root, health-checked.
add_test(NAME dockerfile_build_stage
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dockerfile.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(dockerfile_build_stage PROPERTIES TIMEOUT 60 LABELS "deploy")

# scripts/install-deps.sh --runtime covers every shared library of the
# binary the image ships (the server). The image is built from the release
# preset, so a sanitizer build (which links libasan/libubsan) is not checked.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND TARGET bicameral-server)
  add_test(NAME docker_runtime_packages
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_packages.sh ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE:bicameral-server>)
  set_tests_properties(docker_runtime_packages PROPERTIES TIMEOUT 120 LABELS "deploy")
endif()

# The server accepts the command lines of the image (ENTRYPOINT + CMD) and of
# the Deployment (ENTRYPOINT + args), on loopback: listens, drains on SIGTERM.
if(TARGET bicameral-server)
  add_test(NAME deploy_server_args
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_server_args.py ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE:bicameral-server>)
  set_tests_properties(deploy_server_args PROPERTIES TIMEOUT 180 LABELS "deploy")
endif()

# docker/Dockerfile.gateway: the browser gateway's image (client/web).
add_test(NAME dockerfile_gateway
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dockerfile_gateway.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(dockerfile_gateway PROPERTIES TIMEOUT 60 LABELS "deploy")
