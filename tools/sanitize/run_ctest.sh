#!/usr/bin/env bash
# Runs ctest in a sanitizer build folder (-DTAVS_SANITIZE=address,undefined) with the runtime options
# the sanitizer stage uses: any UBSan report stops the test with a stack, leaks are reported except
# those inside the Vulkan loader, lavapipe, LLVM and the validation layer (lsan.supp).
# Usage: tools/sanitize/run_ctest.sh <build-dir> [ctest arguments...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$1"
shift
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
cd "$build"
exec ctest --output-on-failure "$@"
