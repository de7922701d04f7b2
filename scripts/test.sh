#!/usr/bin/env bash
# Install what is needed, build, and run every test (GoogleTest suites, command-line tests, and
# the installed-package test that builds examples/hello_skill against an installed csf).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --workflow --preset default
