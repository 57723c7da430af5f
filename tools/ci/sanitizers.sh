#!/usr/bin/env bash
# The sanitizer builds of the gate, each in a build directory of its own (ccache keeps their
# objects, so a clean clone rebuilds only what changed).
#   asan  clang++, Debug with -O1 (the CI's clang and Debug build): AddressSanitizer and
#         UndefinedBehaviorSanitizer, any undefined behaviour fatal; ARGUS_WITH_DDS=OFF (the
#         option is built nowhere else, and no unit test needs Fast DDS), running every unit test
#         (ctest -L unit: the in-process GoogleTest suites).
#   tsan  g++, -O1 -g, ThreadSanitizer on the threaded DDS seam (common/src/dds, listeners,
#         doorbells, the stop waker): builds dds_test only and runs its tests (tests/dds:
#         Fast DDS's threads delivering to an Inbox while our loop waits on its Doorbell).
#         Fast DDS is Debian's, not instrumented: what TSan reports inside it is suppressed in
#         tools/ci/tsan.supp, each entry with its reason; a race in our code is fixed.
# Usage: tools/ci/sanitizers.sh asan|tsan [build|test]   (default both)
set -euo pipefail
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
kind=${1:?usage: sanitizers.sh asan|tsan [build|test]} what=${2:-all}

case $kind in
  asan)
    dir=build-asan
    flags="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    config=(-DCMAKE_CXX_COMPILER=clang++-14 -DARGUS_WITH_DDS=OFF)
    type=Debug targets=argus-unit-tests
    # detect_leaks: a leak fails the test too. Processes that link Debian's Fast DDS 2.9.1 would
    # also need new_delete_type_mismatch=0 (it deletes an RTPSReader through a base of another
    # size in ~RTPSReader: FACTS.md); this build has no Fast DDS, so the check stays on.
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    ;;
  tsan)
    dir=build-tsan
    flags="-O1 -g -fsanitize=thread"
    config=(-DCMAKE_CXX_COMPILER=g++)
    type=RelWithDebInfo targets=dds_test
    export TSAN_OPTIONS="suppressions=$root/tools/ci/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
    ;;
  *) echo "sanitizers.sh: unknown kind '$kind' (asan or tsan)" >&2; exit 2 ;;
esac

if [ "$what" != test ]; then
  ARGUS_BUILD_DIR=$dir ARGUS_BUILD_TYPE=$type ARGUS_BUILD_TARGETS=$targets "$root/tools/build.sh" "${config[@]}" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags"
fi
if [ "$what" != build ]; then
  # Only the unit tests are built here: the others are left out by their label.
  cd "$root/$dir"
  ctest --output-on-failure --parallel "$(nproc)" --timeout 600 -L unit
fi
