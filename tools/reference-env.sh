#!/usr/bin/env bash
# Creates the Python environment of tools/requirements.txt (pinned, so fixtures are
# reproducible) and prints its python.
# Usage: tools/reference-env.sh [DIR]
#        DIR defaults to kendali-reference-env in the user's cache folder ($XDG_CACHE_HOME or
#        ~/.cache), outside the clone.
# Then:  DIR/bin/python tools/gen_lti_fixtures.py   (any directory: paths are relative to tools/)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
dir=${1:-${XDG_CACHE_HOME:-$HOME/.cache}/kendali-reference-env}
mkdir -p "$(dirname "$dir")"
[ -x "$dir/bin/python" ] || python3 -m venv "$dir"
# `python -m pip`, not bin/pip: a copied environment keeps its old pip shebang.
"$dir/bin/python" -m pip install -q -r "$here/requirements.txt"
"$dir/bin/python" -c "import control, scipy, numpy, sympy, mpmath; print('python-control', control.__version__, 'scipy', scipy.__version__, 'numpy', numpy.__version__, 'sympy', sympy.__version__, 'mpmath', mpmath.__version__)"
echo "$dir/bin/python"
