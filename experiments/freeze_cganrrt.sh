# Sourced (with `root` set to the repository) by the scripts that start long runs: copies
# build/'s cganrrt and its libraries into a temporary folder, removed on exit, and points `bin`
# and LD_LIBRARY_PATH at it, so that rebuilding build/ never swaps a library under a run that is
# starting or resuming.
frozen=$(mktemp -d "${TMPDIR:-/tmp}/cganrrt-bin.XXXXXX")
trap 'rm -rf "$frozen"' EXIT
cp "$root/build/apps/cganrrt/cganrrt" "$root"/build/*/libcganrrt_*.so "$frozen/"
export LD_LIBRARY_PATH=$frozen${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
bin=$frozen/cganrrt
