# yamllint config for deploy/*.yaml (run by deploy/lint/run-lint.sh).
extends: default
rules:
  line-length:
    max: 120
  document-start: disable
  comments:
    min-spaces-from-content: 2
  truthy:
    check-keys: true
    allowed-values: ["true", "false"]
