# Sourced: sanitizer run-time options shared by sanitize.sh, fuzz.sh and tsan.sh.
# abort_on_error: a report kills the process with SIGABRT, which no test can mistake
# for one of Tutrace's exit codes (ASan's default exit status 1 is "bad input").
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:abort_on_error=1}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:second_deadlock_stack=1}"
# Mesa's own leaks in the offscreen GUI tests are suppressed (scripts/lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lsan.supp:print_suppressions=0}"
