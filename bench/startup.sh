#!/bin/sh
# Start-up cost of the btforge command as a whole process: the lean front `btforge`
# and btforge-full beside it (cli/full_binary.hpp). CPU time (task-clock,
# user + system) per run, mean over RUNS runs, from `perf stat -r`. Compared with an empty C++
# program and with empty programs that only link Simbody or Open MPI (what the command pays for
# libraries it does not use). Figures: bench/RESULTS.md, section "Start-up".
#
#   bench/startup.sh [BTFORGE] [RUNS]      (default build/cli/btforge, 50)
set -eu
BTFORGE=${1:-build/cli/btforge}
RUNS=${2:-50}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo 'int main() { return 0; }' > "$tmp/empty.cpp"
c++ -O2 "$tmp/empty.cpp" -o "$tmp/empty"
printf '#include <iostream>\nint main() { std::cout << ""; }\n' > "$tmp/stdcxx.cpp"
c++ -O2 "$tmp/stdcxx.cpp" -o "$tmp/stdcxx"
c++ -O2 "$tmp/stdcxx.cpp" -o "$tmp/stdcxx_static" -static-libstdc++ -static-libgcc
c++ -O2 "$tmp/stdcxx.cpp" -o "$tmp/stdcxx_all_static" -static
c++ -O2 "$tmp/stdcxx.cpp" -o "$tmp/lean" -Wl,--no-as-needed -lyaml-cpp -ltbb -ltinyxml2
c++ -O2 "$tmp/empty.cpp" -o "$tmp/empty_simbody" -Wl,--no-as-needed -lSimTKsimbody -lSimTKmath -lSimTKcommon
c++ -O2 "$tmp/empty.cpp" -o "$tmp/empty_mpi" -Wl,--no-as-needed $(mpicxx --showme:link)

measure() {  # label, command...
  label=$1; shift
  ms=$(perf stat -x, -e task-clock -r "$RUNS" "$@" 2>&1 >/dev/null | awk -F, '/task-clock/ {print $1}')
  printf '%-40s %8.2f ms CPU\n' "$label" "$ms"
}
measure "empty C++ program" "$tmp/empty"
measure "iostream program, shared libstdc++" "$tmp/stdcxx"
measure "iostream program, -static-libstdc++" "$tmp/stdcxx_static"
measure "iostream program, -static" "$tmp/stdcxx_all_static"
measure "iostream + yaml-cpp, TBB, tinyxml2" "$tmp/lean"
measure "empty program linking Simbody" "$tmp/empty_simbody"
measure "empty program linking Open MPI" "$tmp/empty_mpi"
FULL="$(dirname "$BTFORGE")/btforge-full"
measure "btforge --help (handed to btforge-full)" "$BTFORGE" --help
measure "btforge plan domains/tower3.yaml" "$BTFORGE" plan domains/tower3.yaml
if [ -x "$FULL" ]; then
  measure "btforge-full --help" "$FULL" --help
  measure "btforge-full plan domains/tower3.yaml" "$FULL" plan domains/tower3.yaml
fi
