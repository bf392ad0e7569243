#!/usr/bin/env bash
# Install, build and run every test (what CI runs).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh" --tests
"$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j "$(nproc)")
# The unit and verification tests again under AddressSanitizer and UndefinedBehaviorSanitizer.
"$root/scripts/sanitize.sh"
