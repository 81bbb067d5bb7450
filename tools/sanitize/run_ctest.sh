#!/usr/bin/env bash
# Runs ctest in a sanitizer build folder (-DTAVS_SANITIZE=address,undefined) with the runtime options
# the sanitizer stage uses: any UBSan report stops the test with a stack, leaks are reported except
# those inside the Vulkan loader, lavapipe, LLVM, the validation layer and OpenImageIO (lsan.supp).
# Usage: tools/sanitize/run_ctest.sh <build-dir> [ctest arguments...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "$1" && pwd)"
shift
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
# Keep the driver and the validation layer mapped until the leak report (keep_driver_modules.c). The
# ASan runtime is preloaded first, as it must come first in the initial library list.
cc -shared -fPIC -O1 -o "$build/keep_driver_modules.so" "$here/keep_driver_modules.c" -ldl
export LD_PRELOAD="$(cc -print-file-name=libasan.so):$build/keep_driver_modules.so${LD_PRELOAD:+:$LD_PRELOAD}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
cd "$build"
exec ctest --output-on-failure "$@"
