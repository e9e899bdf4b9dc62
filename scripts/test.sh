#!/usr/bin/env bash
# Install dependencies, build Release and AddressSanitizer/UBSan builds, run
# the whole test suite through ctest in both.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/scripts/deps.sh"
ballast_install_pkgs "${BALLAST_PKGS[@]}" openmpi-bin libopenmpi-dev
jobs=$(nproc)
echo "== Release build"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j"$jobs"
echo "== Release tests"
(cd "$root/build" && ctest --output-on-failure -j"$jobs")
echo "== AddressSanitizer/UBSan build"
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBALLAST_SANITIZE=ON
cmake --build "$root/build-asan" -j"$jobs"
echo "== AddressSanitizer/UBSan tests (all but the label release_only, README.md)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd "$root/build-asan" && ctest --output-on-failure -j"$jobs" -LE release_only)
echo "== MPI build (-DBALLAST_MPI=ON)"
cmake -S "$root" -B "$root/build-mpi" -DCMAKE_BUILD_TYPE=Release -DBALLAST_MPI=ON
# only what the MPI tests run (the program, test_montecarlo; layers_test reads the objects)
cmake --build "$root/build-mpi" -j"$jobs" --target ballast test_montecarlo
echo "== MPI tests: mpirun -np 2 against the serial run, byte for byte; the layers of the MPI objects"
(cd "$root/build-mpi" && ctest --output-on-failure -j1 -R 'mpi_test|test_montecarlo|layers_test')
