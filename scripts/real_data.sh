# Sourced by the scripts that run the tests: where the real DAVIS masks are. They are
# not in the repository (CC BY-NC data); the build reads them from the folder of the
# CMake cache variable TUTRACE_REAL_DATA (by default ../shared/data/real beside the
# checkout), which the environment variable of the same name overrides. A checkout
# cloned from a local one that sits beside the data (git clone . /tmp/x) finds it
# through its origin, so the README's test command works there too. Exported before
# configuring: the first configure takes it as the cache variable's value.
tutrace_find_real_data() {
  local root="$1"
  if [ -n "${TUTRACE_REAL_DATA:-}" ] || [ -d "$root/../shared/data/real" ]; then return 0; fi
  local origin
  origin="$(git -C "$root" remote get-url origin 2>/dev/null || true)"
  if [ -n "$origin" ] && [ -d "$origin/../shared/data/real" ]; then
    TUTRACE_REAL_DATA="$(cd "$origin/../shared/data/real" && pwd)"
    export TUTRACE_REAL_DATA
    echo "tutrace: real sequences from the origin checkout's side: $TUTRACE_REAL_DATA"
  fi
}
tutrace_find_real_data "$root"
