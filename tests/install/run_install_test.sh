#!/usr/bin/env bash
# Installs the already built tree into a scratch prefix, then configures,
# builds and runs a consumer project against it with find_package(tetopt).
set -euo pipefail
build_dir=$1
source_dir=$2
compiler=$3  # the build's compiler: a sanitized library needs its own runtime
python_site=${4:-}  # the Python package's install dir under the prefix; empty: not built
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/tetopt"
test -f "$work/prefix/include/tetopt/mesh/core/tet_mesh.h"
test -f "$work/prefix/include/tetopt/mesh/improve/improve.h"
cmake -S "$source_dir/tests/install/consumer" -B "$work/build" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_CXX_COMPILER="$compiler" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/consumer"
# The Python package: installed where Debian's python3 looks under the
# prefix (for /usr/local, without any PYTHONPATH), and importable from there.
if [ -n "$python_site" ]; then
  test -f "$work/prefix/$python_site/tetopt/__init__.py"
  ls "$work/prefix/$python_site/tetopt/"_tetopt*.so > /dev/null
  /usr/bin/python3 -c "import site, sys; sys.exit(0 if '/usr/local/$python_site' in site.getsitepackages() else 1)"
  (cd "$work" && PYTHONPATH="$work/prefix/$python_site" /usr/bin/python3 -c \
    "import tetopt, os; assert tetopt.__file__.startswith('$work/prefix/'), tetopt.__file__; print('python package ok')")
fi
